// Issue #16: the blow's embedment reaches the GUI's automatic matches (a pile whose skin friction starts
// at the gauges: the top element carries soil), is saved with the project, and re-analyses of the solution
// use the soil top it was found with.

#include <QFileInfo>

#include "GuiFixture.h"
#include "ProjectController.h"
#include "match/ForwardModel.h"
#include "project/ProjectFile.h"

namespace {

using dm::test::GuiFixture;

class EmbedmentGuiTest : public GuiFixture {};

TEST_F(EmbedmentGuiTest, AutoMatchUsesTheBlowsEmbedmentAndTheProjectKeepsIt) {
  ASSERT_TRUE(openToledo());
  m_window->projects()->startFromShownRecord();
  dm::AnalysisController* analysis = m_window->analysis();
  EXPECT_FALSE(analysis->embedment().has_value());

  // Without an embedment the thesis's rule holds: the top element carries no soil (A3.6).
  const int plain = match(QStringLiteral("auto"));
  ASSERT_GE(plain, 0);
  const dm::Solution& first = m_window->projects()->project().blows[0].solutions[static_cast<std::size_t>(plain)];
  EXPECT_LT(first.soilTop_m, 0.0);
  EXPECT_EQ(first.soil.ultimate_N(0), 0.0);

  // The pile is embedded over its whole length: soil from the gauges down, the top element included.
  const double length = m_window->blow().pile.length();
  // What Analysis -> Embedment does after its dialog: set it and tell the project.
  analysis->setEmbedment(length);
  Q_EMIT analysis->embedmentEdited(length);
  EXPECT_TRUE(m_window->projects()->modified());
  const int embedded = match(QStringLiteral("auto"));
  ASSERT_GE(embedded, 0);
  EXPECT_TRUE(analysis->lastRequest().embedment_m.has_value());
  const dm::Solution& second = m_window->projects()->project().blows[0].solutions[static_cast<std::size_t>(embedded)];
  EXPECT_DOUBLE_EQ(second.soilTop_m, 0.0);
  EXPECT_GT(second.soil.ultimate_N(0), 0.0) << "the top element carries soil when the embedment says so";
  const dm::ForwardModelParams fp = dm::forwardParamsOf(second);
  EXPECT_DOUBLE_EQ(fp.soilTop_m, 0.0);
  EXPECT_EQ(fp.pileModel, second.pileModel);

  // Saved and read back: the blow's embedment and the solution's soil top.
  const QString path = dir("embedded.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  const dm::Project back = dm::ProjectFile::read(path.toStdString());
  ASSERT_TRUE(back.blows[0].embedment_m.has_value());
  EXPECT_DOUBLE_EQ(*back.blows[0].embedment_m, length);
  EXPECT_DOUBLE_EQ(back.blows[0].solutions[static_cast<std::size_t>(embedded)].soilTop_m, 0.0);
  EXPECT_LT(back.blows[0].solutions[static_cast<std::size_t>(plain)].soilTop_m, 0.0);

  // Reopened, the blow's embedment is the one new matches use.
  newWindow();
  ASSERT_TRUE(m_window->openFile(path, &error)) << error.toStdString();
  ASSERT_TRUE(m_window->analysis()->embedment().has_value());
  EXPECT_DOUBLE_EQ(*m_window->analysis()->embedment(), length);
}

}  // namespace

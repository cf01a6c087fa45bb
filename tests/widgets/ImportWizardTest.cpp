// The generic CSV/ASCII import wizard (issue #4 §1), filled programmatically off-screen: the preview shows
// the first lines, the pages build the committed mapping tests/data/import/time_2f_2a.json, mappings
// round-trip through Save/Load (also with a segmented pile), two files import into two records equal to
// dm::importCsv of the same files, and a malformed file among them gives its file and line and no records.
// The autodetection fills the pages: a semicolon file with decimal commas goes through the wizard's buttons with
// only the pile entered and gives SI channels; the plot preview shows the mapped columns in SI; a PNG is refused
// by name and Next stays disabled. Golden images of the columns page at 1366x768 and 1920x1080.
// The pages are grabbed to /tmp/dm_import_wizard_page*.png for a look.

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QPixmap>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>

#include "ImageCompare.h"
#include "TestHelpers.h"
#include "record/CsvImport.h"
#include "record/CsvImportSpecJson.h"
#include "units/Units.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/ImportColumnsPage.h"
#include "widgets/ImportPilePage.h"
#include "widgets/ImportPlotPreview.h"
#include "widgets/ImportPreviewModel.h"
#include "widgets/ImportPreviewPage.h"
#include "widgets/ImportWizard.h"
#include "widgets/PlotView.h"

static void PrintTo(const QString& s, std::ostream* os) { *os << '"' << s.toStdString() << '"'; }

namespace {

QString dataPath(const char* rel) { return QString::fromStdString(dm::test::sourcePath(rel)); }

const char* const kSpec = "tests/data/import/time_2f_2a.json";
const char* const kSemicolon = "tests/data/import/semicolon_kN_g.csv";

//! The data rows of semicolon_kN_g.csv read independently of the engine: t (ms), F1, F2 (kN), A1, A2 (g).
std::vector<std::vector<double>> semicolonRows() {
  std::ifstream in(dm::test::sourcePath(kSemicolon));
  std::string line;
  std::vector<std::vector<double>> rows;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n <= 3) continue;  // two metadata lines and the header
    for (char& c : line) c = c == ',' ? '.' : (c == ';' ? ' ' : c);
    std::istringstream cells(line);
    std::vector<double> row;
    for (double v = 0.0; cells >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

class ImportWizardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_a = dataPath("tests/data/import/blow_a.csv");
    m_b = dataPath("tests/data/import/blow_b.csv");
    m_bad = dataPath("tests/data/bad/csvimport/non_numeric.csv");
    ASSERT_TRUE(m_tmp.isValid());
  }

  //! Enters the mapping of time_2f_2a.json by hand: time (ms), F1, F2 (kN), A1, A2 (g), US pile with c.
  void fill(dm::ImportWizard& w, const QStringList& files) {
    w.setFiles(files);
    auto* cols = w.columnsPage();
    ASSERT_EQ(cols->columnCount(), 5);
    ASSERT_TRUE(cols->setColumn(0, "time", "ms"));
    ASSERT_TRUE(cols->setColumn(1, "F1", "kN"));
    ASSERT_TRUE(cols->setColumn(2, "F2", "kN"));
    ASSERT_TRUE(cols->setColumn(3, "A1", "g"));
    ASSERT_TRUE(cols->setColumn(4, "A2", "g"));
    auto* pile = w.pilePage();
    pile->setUnitSystem(dm::units::System::US);
    pile->setWaveInput(dm::ImportPilePage::WaveInput::WaveSpeed);
    pile->setSegment(0, 59.06, 9.765, 30000.0, 17000.0);  // ft, in², ksi, ft/s as in the JSON
    pile->setNameAndBlow("generic import", "7");
  }

  static nlohmann::json specJson(const dm::ImportWizard& w) {
    dm::CsvImportSpec spec;
    QString error;
    EXPECT_TRUE(w.buildSpec(spec, &error)) << error.toStdString();
    return dm::importSpecToJson(spec);
  }

  //! Columns exactly, pile quantities to 1e-11 relative (the pile page shows 12 significant digits).
  static void expectSameSpec(const nlohmann::json& a, const nlohmann::json& b) {
    nlohmann::json pa = a, pb = b;
    pa.erase("pile");
    pb.erase("pile");
    EXPECT_EQ(pa, pb);
    const auto flat = [](const nlohmann::json& j) {
      return j["pile"].contains("segments") ? j["pile"]["segments"] : nlohmann::json::array({j["pile"]});
    };
    const nlohmann::json sa = flat(a), sb = flat(b);
    ASSERT_EQ(sa.size(), sb.size());
    for (std::size_t i = 0; i < sa.size(); ++i)
      for (const char* key : {"length_m", "area_m2", "modulus_Pa", "density_kgpm3"})
        EXPECT_TRUE(dm::test::relClose(sa[i][key].get<double>(), sb[i][key].get<double>(), 1e-11))
            << "segment " << i << " " << key;
  }

  QString m_a, m_b, m_bad;
  QTemporaryDir m_tmp;
};

TEST_F(ImportWizardTest, PreviewShowsTheFirstLinesAndNamesTheColumns) {
  dm::ImportWizard w;
  w.setFiles({m_a, m_b});
  const dm::ImportPreviewModel& model = w.previewPage()->previewModel();
  EXPECT_EQ(model.rowCount(), dm::ImportPreviewPage::kPreviewLines);  // blow_a.csv has 41 lines
  EXPECT_EQ(model.columnCount(), 5);
  EXPECT_EQ(model.cell(0, 0), QString("time_ms"));
  EXPECT_EQ(model.cell(1, 0), QString("0.0000"));
  EXPECT_EQ(model.cell(6, 1), QString("125.1476"));                          // t = 0.25 ms: 800 sin(0.05 pi) kN
  EXPECT_EQ(model.headerData(6, Qt::Vertical, Qt::DisplayRole).toInt(), 7);  // the file's line number
  auto* view = w.previewPage()->findChild<QTableView*>("preview");
  ASSERT_NE(view, nullptr);
  EXPECT_EQ(view->model(), &model);
  EXPECT_EQ(w.previewPage()->columnNames(), QStringList({"time_ms", "F1_kN", "F2_kN", "A1_g", "A2_g"}));
  EXPECT_EQ(w.columnsPage()->columnCount(), 5);

  // Without a header row the columns are numbered, and the second file can be previewed.
  dm::CsvImportSpec layout;
  layout.hasHeaderRow = false;
  layout.skipLines = 1;
  w.previewPage()->load(layout);
  EXPECT_EQ(w.previewPage()->columnNames().front(), QString("Column 1"));
  EXPECT_EQ(w.previewPage()->firstDataRow().front(), QString("0.0000"));
  w.previewPage()->selectFile(1);
  EXPECT_EQ(model.cell(6, 1), QString("101.6824"));  // 650 sin(0.05 pi) kN
}

TEST_F(ImportWizardTest, FilledPagesGiveTheCommittedMapping) {
  dm::ImportWizard w;
  fill(w, {m_a});
  EXPECT_EQ(specJson(w), dm::importSpecToJson(dm::readImportSpec(dm::test::sourcePath(kSpec))));
}

TEST_F(ImportWizardTest, MappingRoundTripsThroughSaveAndLoad) {
  dm::ImportWizard w;
  fill(w, {m_a});
  const QString path = m_tmp.filePath("mapping.json");
  QString error;
  ASSERT_TRUE(w.saveMapping(path, &error)) << error.toStdString();
  EXPECT_EQ(dm::importSpecToJson(dm::readImportSpec(path.toStdString())), specJson(w));  // the file itself

  dm::ImportWizard fresh;  // default SI pile entry with ρ: the loaded pile is shown converted
  fresh.setFiles({m_b});
  ASSERT_TRUE(fresh.loadMapping(path, &error)) << error.toStdString();
  EXPECT_EQ(fresh.columnsPage()->role(2), QString("F2"));
  EXPECT_EQ(fresh.columnsPage()->unit(3), QString("g"));
  expectSameSpec(specJson(fresh), specJson(w));

  // The committed mapping loads too, and a broken one leaves the pages as they were.
  ASSERT_TRUE(fresh.loadMapping(dataPath(kSpec), &error)) << error.toStdString();
  expectSameSpec(specJson(fresh), dm::importSpecToJson(dm::readImportSpec(dm::test::sourcePath(kSpec))));
  QFile broken(m_tmp.filePath("broken.json"));
  ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
  broken.write("{\"columns\": [");
  broken.close();
  const nlohmann::json before = specJson(fresh);
  EXPECT_FALSE(fresh.loadMapping(broken.fileName(), &error));
  EXPECT_TRUE(error.contains("broken.json")) << error.toStdString();
  EXPECT_EQ(specJson(fresh), before);
}

TEST_F(ImportWizardTest, SaveAndLoadButtonsUseTheMappingChooser) {
  dm::ImportWizard w;
  fill(w, {m_a});
  EXPECT_FALSE(w.button(QWizard::CustomButton1)->isEnabled());  // no chooser, no dialog
  const QString path = m_tmp.filePath("chosen.json");
  int asked = 0;
  w.setMappingChooser([&](QWidget*, bool save) {
    ++asked;
    EXPECT_EQ(save, asked == 1);
    return path;
  });
  w.button(QWizard::CustomButton1)->click();  // Save mapping…
  ASSERT_TRUE(QFile::exists(path));
  w.pilePage()->setNameAndBlow("changed", "8");
  w.button(QWizard::CustomButton2)->click();  // Load mapping…
  EXPECT_EQ(asked, 2);
  dm::CsvImportSpec spec;
  ASSERT_TRUE(w.buildSpec(spec, nullptr));
  EXPECT_EQ(spec.blow, "7");
}

TEST_F(ImportWizardTest, SegmentedPileRoundTrips) {
  dm::ImportWizard w;
  fill(w, {m_a});
  auto* pile = w.pilePage();
  pile->setUnitSystem(dm::units::System::SI);
  pile->setWaveInput(dm::ImportPilePage::WaveInput::Density);
  pile->setSegment(0, 10.0, 0.0063, 207.0, 7850.0);  // m, m², GPa, kg/m³
  pile->setSegment(1, 8.0, 0.0050, 207.0, 7850.0);
  EXPECT_EQ(pile->segmentCount(), 2);
  dm::CsvImportSpec spec;
  ASSERT_TRUE(w.buildSpec(spec, nullptr));
  ASSERT_EQ(spec.pile.segments().size(), 2U);
  EXPECT_DOUBLE_EQ(spec.pile.length(), 18.0);
  EXPECT_DOUBLE_EQ(spec.pile.segments()[1].area_m2, 0.0050);
  EXPECT_DOUBLE_EQ(spec.pile.segments()[0].modulus_Pa, 207e9);
  const QString path = m_tmp.filePath("segments.json");
  ASSERT_TRUE(w.saveMapping(path, nullptr));
  const dm::CsvImportSpec read = dm::readImportSpec(path.toStdString());
  ASSERT_EQ(read.pile.segments().size(), 2U);
  EXPECT_EQ(read.pile.segments()[1].length_m, 8.0);
  dm::ImportWizard fresh;
  fresh.setFiles({m_a});
  ASSERT_TRUE(fresh.loadMapping(path, nullptr));
  EXPECT_EQ(fresh.pilePage()->segmentCount(), 2);
  expectSameSpec(specJson(fresh), specJson(w));
}

TEST_F(ImportWizardTest, BadColumnMappingsAreNamed) {
  dm::ImportWizard w;
  fill(w, {m_a});
  auto* cols = w.columnsPage();
  QString error;
  dm::CsvImportSpec spec;
  ASSERT_TRUE(cols->setColumn(1, "F2"));
  EXPECT_FALSE(w.buildSpec(spec, &error));
  EXPECT_TRUE(error.contains("F2 is assigned to columns 2 and 3")) << error.toStdString();
  ASSERT_TRUE(cols->setColumn(1, "F3"));
  EXPECT_FALSE(w.buildSpec(spec, &error));
  EXPECT_TRUE(error.contains("F2 is mapped but F1 is not")) << error.toStdString();  // F1 is gone
  ASSERT_TRUE(cols->setColumn(1, "F1"));
  ASSERT_TRUE(cols->setColumn(4, "V1", "ftps"));
  EXPECT_FALSE(w.buildSpec(spec, &error));
  EXPECT_TRUE(error.contains("mixed")) << error.toStdString();  // CsvImportSpec::validate()
  EXPECT_FALSE(cols->setColumn(4, "A2", "kN"));                 // not an acceleration unit
  ASSERT_TRUE(cols->setColumn(4, "A2", "ftps2", 1.5));
  ASSERT_TRUE(cols->setColumn(0, "ignore"));
  EXPECT_FALSE(w.buildSpec(spec, &error));
  EXPECT_TRUE(error.contains("sampling rate")) << error.toStdString();
  cols->setSamplingRate(20000.0);
  ASSERT_TRUE(w.buildSpec(spec, &error)) << error.toStdString();
  ASSERT_TRUE(spec.samplingRate_Hz.has_value());
  EXPECT_EQ(*spec.samplingRate_Hz, 20000.0);
  EXPECT_EQ(spec.columns.back().unit, "ftps2");
  EXPECT_EQ(spec.columns.back().scale, 1.5);
}

TEST_F(ImportWizardTest, TwoFilesImportLikeCsvImport) {
  dm::ImportWizard w;
  fill(w, {m_a, m_b});
  QString error;
  ASSERT_TRUE(w.runImport(&error)) << error.toStdString();
  const auto& blows = w.importedBlows();
  ASSERT_EQ(blows.size(), 2U);
  const dm::CsvImportSpec committed = dm::readImportSpec(dm::test::sourcePath(kSpec));
  for (std::size_t i = 0; i < 2; ++i) {
    const dm::Record direct = dm::importCsv(blows[i].file.toStdString(), committed);
    const dm::Record& r = blows[i].record;
    ASSERT_EQ(r.sampleCount(), 40);
    EXPECT_EQ(r.time_s, direct.time_s);
    ASSERT_EQ(r.force_N.size(), 2U);
    ASSERT_EQ(r.motion.size(), 2U);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(r.force_N[k], direct.force_N[k]);
      EXPECT_EQ(r.motion[k], direct.motion[k]);
    }
    EXPECT_EQ(r.pile.length(), direct.pile.length());
  }
  EXPECT_EQ(blows[0].file, m_a);
  EXPECT_EQ(blows[0].record.blow, "blow_a");  // several files: blow ids from the file names
  EXPECT_EQ(blows[1].record.blow, "blow_b");
  EXPECT_NEAR(blows[0].record.force_N[1](5), 1.05 * 125.1476e3, 0.1);  // line 7: F2 = 1.05 F1, kN -> N
}

TEST_F(ImportWizardTest, MalformedFileAmongThemGivesFileLineAndNoRecords) {
  dm::ImportWizard w;
  fill(w, {m_a, m_b});
  ASSERT_TRUE(w.runImport(nullptr));
  ASSERT_EQ(w.importedBlows().size(), 2U);
  w.setFiles({m_a, m_bad, m_b});
  QString error;
  EXPECT_FALSE(w.runImport(&error));
  EXPECT_TRUE(w.importedBlows().empty());
  EXPECT_TRUE(error.contains("non_numeric.csv:3:")) << error.toStdString();  // "ten" on line 3
  EXPECT_TRUE(error.contains("non-numeric value 'ten'")) << error.toStdString();

  dm::CsvImportSpec spec;
  ASSERT_TRUE(w.buildSpec(spec, nullptr));
  error.clear();
  EXPECT_TRUE(dm::importAll({m_a, m_b, m_bad}, spec, &error).empty());
  EXPECT_TRUE(error.startsWith(m_bad + ":3:")) << error.toStdString();

  // Finish (Import) on the last page: the wizard stays there and shows the error.
  w.restart();
  w.next();
  w.next();
  ASSERT_EQ(w.currentPage(), w.pilePage());
  EXPECT_FALSE(w.validateCurrentPage());
  EXPECT_TRUE(w.pilePage()->status().contains("non_numeric.csv:3:")) << w.pilePage()->status().toStdString();
}

TEST_F(ImportWizardTest, PagesRenderOffscreen) {
  dm::ImportWizard w;
  fill(w, {m_a, m_b});
  w.show();
  for (int page = 1; page <= 3; ++page) {
    QApplication::processEvents();
    const QImage image = w.grab().toImage();
    ASSERT_FALSE(image.isNull());
    EXPECT_GE(image.width(), 700);
    image.save(QDir::temp().filePath(QStringLiteral("dm_import_wizard_page%1.png").arg(page)));
    w.next();
  }
}

}  // namespace

namespace {

TEST_F(ImportWizardTest, SemicolonFileIsDetectedAndImportsWithOnlyThePileEntered) {
  const QString file = dataPath(kSemicolon);
  dm::ImportWizard w;
  w.show();
  w.setFiles({file});
  dm::CsvImportSpec layout;
  w.previewPage()->applyTo(layout);
  EXPECT_EQ(layout.delimiter, ';');
  EXPECT_EQ(layout.decimalSeparator, ',');
  EXPECT_EQ(layout.skipLines, 2);
  EXPECT_TRUE(layout.hasHeaderRow);
  EXPECT_TRUE(w.previewPage()->status().contains("semicolon delimiter")) << w.previewPage()->status().toStdString();
  auto* cols = w.columnsPage();
  ASSERT_EQ(cols->columnCount(), 5);
  const QStringList roles{"time", "F1", "F2", "A1", "A2"}, units{"ms", "kN", "kN", "g", "g"};
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(cols->role(c), roles[c]) << c;
    EXPECT_EQ(cols->unit(c), units[c]) << c;
  }

  // Next, Next, the pile, Import: the wizard's own buttons, nothing else entered.
  ASSERT_TRUE(w.button(QWizard::NextButton)->isEnabled());
  w.button(QWizard::NextButton)->click();
  ASSERT_EQ(w.currentPage(), w.columnsPage());
  w.button(QWizard::NextButton)->click();
  ASSERT_EQ(w.currentPage(), w.pilePage());
  w.pilePage()->setSegment(0, 18.0, 0.0063, 207.0, 7850.0);  // m, m², GPa, kg/m³
  w.button(QWizard::FinishButton)->click();
  EXPECT_EQ(w.result(), QDialog::Accepted) << w.pilePage()->status().toStdString();
  ASSERT_EQ(w.importedBlows().size(), 1U);
  const dm::Record& r = w.importedBlows()[0].record;
  const auto rows = semicolonRows();
  ASSERT_EQ(rows.size(), 40U);
  ASSERT_EQ(r.sampleCount(), 40);
  ASSERT_EQ(r.force_N.size(), 2U);
  ASSERT_EQ(r.motion.size(), 2U);
  EXPECT_EQ(r.motionKind, dm::MotionKind::Acceleration);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    ASSERT_EQ(rows[i].size(), 5U);
    EXPECT_NEAR(r.time_s(k), rows[i][0] / 1000.0, 1e-15) << i;
    EXPECT_NEAR(r.force_N[0](k), 1000.0 * rows[i][1], 1e-9) << i;
    EXPECT_NEAR(r.force_N[1](k), 1000.0 * rows[i][2], 1e-9) << i;
    EXPECT_NEAR(r.motion[0](k), 9.80665 * rows[i][3], 1e-12) << i;
    EXPECT_NEAR(r.motion[1](k), 9.80665 * rows[i][4], 1e-12) << i;
  }
  EXPECT_GT(r.force_N[0].maxCoeff(), 700e3);  // the 800 kN pulse, so the rows above are not all zero
  EXPECT_NEAR(r.pile.length(), 18.0, 1e-12);
}

TEST_F(ImportWizardTest, DetectedRolesCanStillBeChanged) {
  dm::ImportWizard w;
  w.setFiles({dataPath(kSemicolon)});
  auto* cols = w.columnsPage();
  ASSERT_TRUE(cols->setColumn(2, "ignore"));
  ASSERT_TRUE(cols->setColumn(4, "A2", "mps2"));
  w.pilePage()->setSegment(0, 18.0, 0.0063, 207.0, 7850.0);
  dm::CsvImportSpec spec;
  QString error;
  ASSERT_TRUE(w.buildSpec(spec, &error)) << error.toStdString();
  ASSERT_EQ(spec.columns.size(), 4U);  // time, F1, A1, A2
  EXPECT_EQ(spec.columns[1].column, 1);
  EXPECT_EQ(spec.columns[3].unit, "mps2");
}

TEST_F(ImportWizardTest, ALoadedMappingIsKeptWhenFilesAreAddedLater) {
  dm::ImportWizard w;
  QString error;
  ASSERT_TRUE(w.loadMapping(dataPath(kSpec), &error)) << error.toStdString();  // comma, time_ms first
  w.setFiles({dataPath(kSemicolon)});
  dm::CsvImportSpec layout;
  w.previewPage()->applyTo(layout);
  EXPECT_EQ(layout.delimiter, ',');  // the mapping's, not the detected ';'
  EXPECT_EQ(layout.skipLines, 0);
  ASSERT_TRUE(w.autodetect());  // asked for explicitly, the detection replaces it
  w.previewPage()->applyTo(layout);
  EXPECT_EQ(layout.delimiter, ';');
  EXPECT_EQ(w.columnsPage()->role(3), QString("A1"));
}

TEST_F(ImportWizardTest, PlotPreviewShowsTheMappedColumnsInSi) {
  dm::ImportWizard w;
  w.setFiles({dataPath(kSemicolon)});
  const dm::ImportPlotPreview* preview = w.columnsPage()->plotPreview();
  const auto rows = semicolonRows();
  const auto expectCurve = [&](const dm::PlotView* plot, const char* id, int column, double factor) {
    const QwtPlotCurve* c = plot->curve(QString::fromLatin1(id));
    ASSERT_NE(c, nullptr) << id;
    ASSERT_EQ(c->dataSize(), rows.size()) << id;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_NEAR(c->sample(static_cast<int>(i)).x(), rows[i][0], 1e-12) << id << " " << i;  // ms
      EXPECT_NEAR(c->sample(static_cast<int>(i)).y(), factor * rows[i][static_cast<std::size_t>(column)], 1e-9)
          << id << " " << i;
    }
  };
  expectCurve(preview->forcePlot(), "F1", 1, 1.0);  // kN on the plot: the engine's N / 1000
  expectCurve(preview->forcePlot(), "F2", 2, 1.0);
  expectCurve(preview->motionPlot(), "A1", 3, 9.80665);  // g -> m/s²
  expectCurve(preview->motionPlot(), "A2", 4, 9.80665);
  EXPECT_TRUE(preview->message().isEmpty()) << preview->message().toStdString();

  // A scale factor and a role change show at once.
  ASSERT_TRUE(w.columnsPage()->setColumn(1, "F1", "kN", 2.0));
  expectCurve(preview->forcePlot(), "F1", 1, 2.0);
  ASSERT_TRUE(w.columnsPage()->setColumn(2, "ignore"));
  EXPECT_EQ(preview->forcePlot()->curve("F2"), nullptr);
  ASSERT_TRUE(w.columnsPage()->setColumn(4, "A2", "ftps2"));
  expectCurve(preview->motionPlot(), "A2", 4, dm::units::ft);  // ft/s² -> m/s²
}

TEST_F(ImportWizardTest, BinaryFileIsRefusedByNameAndNextStaysDisabled) {
  const QString png = dataPath("tests/data/golden/record.png");
  dm::ImportWizard w;
  w.show();
  w.setFiles({png});
  const QString status = w.previewPage()->status();
  EXPECT_TRUE(status.startsWith(png + ": not a text file")) << status.toStdString();
  EXPECT_FALSE(status.contains("unbalanced")) << status.toStdString();
  EXPECT_EQ(w.previewPage()->previewModel().rowCount(), 0);
  EXPECT_FALSE(w.previewPage()->isComplete());
  EXPECT_FALSE(w.button(QWizard::NextButton)->isEnabled());
  EXPECT_FALSE(w.validateCurrentPage());
  EXPECT_EQ(w.currentPage(), w.previewPage());
  QApplication::processEvents();
  w.grab().save(QDir::temp().filePath(QStringLiteral("dm_import_wizard_binary.png")));  // for a look

  // A text file previewed first: Next is enabled, but the PNG further down the list still stops it.
  w.setFiles({m_a, png});
  EXPECT_TRUE(w.button(QWizard::NextButton)->isEnabled());
  w.button(QWizard::NextButton)->click();
  EXPECT_EQ(w.currentPage(), w.previewPage());
  EXPECT_TRUE(w.previewPage()->status().startsWith(png + ": not a text file"))
      << w.previewPage()->status().toStdString();
}

//! The columns page with the plot preview of semicolon_kN_g.csv, the wizard at a whole screen's size.
void expectColumnsPageGolden(const QSize& size, const QString& name) {
  const QString golden = dm::test::goldenPath(name);
  if (QT_VERSION_MAJOR >= 6 && !QFile::exists(golden) && !qEnvironmentVariableIsSet("DM_UPDATE_GOLDEN"))
    GTEST_SKIP() << "no Qt 6 golden image " << golden.toStdString() << " yet (DM_UPDATE_GOLDEN=1 writes it)";
  dm::ImportWizard w;
  w.resize(size);
  w.show();
  w.setFiles({dataPath(kSemicolon)});
  w.next();
  ASSERT_EQ(w.currentPage(), w.columnsPage());
  QApplication::processEvents();
  ASSERT_EQ(w.size(), size);
  QTemporaryDir dir;
  dir.setAutoRemove(false);  // keeps actual/diff images of a failure
  const QImage image = w.grab().toImage();
  image.save(QDir::temp().filePath(name));
  const auto r = dm::test::compareToGolden(image, golden, dir.path());
  std::printf("golden %s: %s\n", qPrintable(name), qPrintable(r.message));
  EXPECT_TRUE(r.ok) << r.message.toStdString();
}

TEST_F(ImportWizardTest, GoldenColumnsPage1366x768) {
  expectColumnsPageGolden(QSize(1366, 768), QStringLiteral("import_wizard_columns_1366x768.png"));
}

TEST_F(ImportWizardTest, GoldenColumnsPage1920x1080) {
  expectColumnsPageGolden(QSize(1920, 1080), QStringLiteral("import_wizard_columns_1920x1080.png"));
}

}  // namespace

// The Markers dock's time base (issue #20 item 10): every time row names its base, t_m is after impact as on
// the plots, and only the impact is on the record's own clock.

#include <vector>

#include <gtest/gtest.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

#include "SyntheticBlow.h"
#include "units/Units.h"
#include "widgets/MarkerPanel.h"

namespace {

//! The form label of the row that holds \p field (the box sits in a row widget with its unit and button).
QString rowLabel(const QWidget* field) {
  for (const QFormLayout* form : field->window()->findChildren<QFormLayout*>()) {
    for (const QWidget* w = field; w; w = w->parentWidget())
      if (auto* label = qobject_cast<QLabel*>(form->labelForField(const_cast<QWidget*>(w)))) return label->text();
  }
  return {};
}

TEST(MarkerPanel, TimeLabelsNameTheirBase) {
  dm::MarkerPanel panel;
  EXPECT_EQ(rowLabel(panel.impactBox()), dm::MarkerPanel::kImpactLabel);
  EXPECT_TRUE(rowLabel(panel.impactBox()).contains(QStringLiteral("record clock")));
  EXPECT_EQ(rowLabel(panel.tMaxBox()), dm::MarkerPanel::kTMaxLabel);
  EXPECT_TRUE(rowLabel(panel.tMaxBox()).contains(QStringLiteral("after impact")));
}

TEST(MarkerPanel, ShowsTmAfterImpactAndImpactOnTheRecordClock) {
  dm::BlowSignals blow = dm::test::syntheticBlow();
  blow.impactTime_s = 5.065e-3;  // where the record's own clock put the impact
  blow.tMaxVelocity_s = 1.485e-3;
  dm::MarkerPanel panel;
  panel.setBlow(blow, dm::ConditioningParams{}, false);
  EXPECT_DOUBLE_EQ(panel.impactBox()->value(), 5.065);
  EXPECT_DOUBLE_EQ(panel.tMaxBox()->value(), 1.485);
  std::vector<double> entered;
  QObject::connect(&panel, &dm::MarkerPanel::tMaxEntered, [&](double t_s) { entered.push_back(t_s); });
  panel.tMaxBox()->setValue(2.25);
  ASSERT_EQ(entered.size(), 1u);
  EXPECT_DOUBLE_EQ(entered[0], 2.25e-3);
}

}  // namespace

// The Data quality dock's panel (issue #15): one row per check with its light, status, value and limit in
// display form; selecting a row explains the check and emits its name.

#include <cmath>
#include <utility>

#include <gtest/gtest.h>
#include <QStringList>
#include <QTableWidget>

#include "widgets/DataQualityPanel.h"

namespace {

dm::QualityReport report() {
  dm::QualityReport r;
  dm::QualityCheck a;
  a.name = "clipping";
  a.status = dm::QualityStatus::Fail;
  a.value = 18.0;
  a.limit = 6.0;
  a.unit = "samples";
  a.channels = {"A1", "A2"};
  a.message = "Both accelerometers saturate.";
  a.faultStart_s = 1.0e-3;
  a.faultEnd_s = 1.5e-3;
  r.add(std::move(a));
  dm::QualityCheck b;
  b.name = "proportionality";
  b.status = dm::QualityStatus::Fail;
  b.value = 1.51;
  b.rule = dm::LimitRule::Within;
  b.bandLow = 0.8;
  b.bandHigh = 1.2;
  b.limit = 1.2;
  b.unit = "ratio";
  b.message = "F/Zv = 1.51";
  r.add(std::move(b));
  dm::QualityCheck c;
  c.name = "wave_speed";
  c.value = std::nan("");
  c.limit = std::nan("");
  c.unit = "ratio";
  c.rule = dm::LimitRule::Within;
  c.message = "No clear tension echo.";
  r.add(std::move(c));
  dm::QualityCheck d;
  d.name = "sampling";
  d.value = 20000.0;
  d.rule = dm::LimitRule::AtLeast;
  d.limit = 10000.0;
  d.unit = std::string("Hz");  // a literal this short trips GCC 12's -Wmaybe-uninitialized (Qt 6 build)
  d.message = "fine";
  r.add(std::move(d));
  return r;
}

TEST(DataQualityPanel, ListsEveryCheckWithStatusValueAndLimit) {
  dm::DataQualityPanel panel;
  panel.setReport(report(), QStringLiteral("blow 1: fail"));
  QTableWidget* t = panel.table();
  ASSERT_EQ(t->rowCount(), 4);
  EXPECT_EQ(t->item(0, dm::DataQualityPanel::Check)->text(), QStringLiteral("clipping (A1, A2)"));
  EXPECT_EQ(t->item(0, dm::DataQualityPanel::Status)->text(), QStringLiteral("fail"));
  EXPECT_EQ(t->item(0, dm::DataQualityPanel::Value)->text(), QStringLiteral("18 samples"));
  EXPECT_EQ(t->item(0, dm::DataQualityPanel::Limit)->text(), QStringLiteral("\u2264 6 samples"));
  EXPECT_FALSE(t->item(0, dm::DataQualityPanel::Light)->icon().isNull());
  // Value and limit are the same kind of number (issue #15, C): the ratio beside its band, not beside 0.2.
  EXPECT_EQ(t->item(1, dm::DataQualityPanel::Value)->text(), QStringLiteral("1.510"));
  EXPECT_EQ(t->item(1, dm::DataQualityPanel::Limit)->text(), QStringLiteral("0.80 \u2013 1.20"));
  EXPECT_TRUE(t->item(1, dm::DataQualityPanel::Limit)->toolTip().contains(QStringLiteral("fail band")));
  EXPECT_EQ(t->item(2, dm::DataQualityPanel::Status)->text(), QStringLiteral("not judged"));
  EXPECT_EQ(t->item(2, dm::DataQualityPanel::Value)->text(), QStringLiteral("\u2014"));
  EXPECT_EQ(t->item(2, dm::DataQualityPanel::Limit)->text(), QStringLiteral("\u2014"));
  EXPECT_EQ(t->item(3, dm::DataQualityPanel::Value)->text(), QStringLiteral("20 kHz"));
  EXPECT_EQ(t->item(3, dm::DataQualityPanel::Limit)->text(), QStringLiteral("\u2265 10 kHz"));
  panel.clear();
  EXPECT_EQ(panel.table()->rowCount(), 0);
}

TEST(DataQualityPanel, SelectingACheckExplainsItAndEmitsItsName) {
  dm::DataQualityPanel panel;
  panel.setReport(report(), QStringLiteral("blow 1"));
  QStringList selected;
  QObject::connect(&panel, &dm::DataQualityPanel::checkSelected, [&](const QString& name) { selected << name; });
  ASSERT_TRUE(panel.selectCheck(QStringLiteral("clipping")));
  EXPECT_EQ(selected, QStringList{QStringLiteral("clipping")});
  EXPECT_TRUE(panel.messageText().contains(QStringLiteral("Both accelerometers saturate.")));
  EXPECT_TRUE(panel.messageText().contains(QStringLiteral("1.00")));  // the time range at fault, ms
  EXPECT_FALSE(panel.selectCheck(QStringLiteral("loose_gauge")));
}

}  // namespace

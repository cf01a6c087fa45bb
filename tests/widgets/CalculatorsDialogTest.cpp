// CalculatorsDialog (the Tools menu's field calculators) against the thesis's worked numbers of
// tests/core/FieldCalculatorsTest.cpp and hand computations, unit switching, and error display.

#include <cmath>
#include <ostream>

#include <gtest/gtest.h>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QPlainTextEdit>
#include <QTabWidget>

#include "TestHelpers.h"
#include "calc/CalculatorSpec.h"
#include "units/Units.h"
#include "widgets/CalculatorsDialog.h"
#include "widgets/DisplayQuantity.h"

// Readable QString / QStringList values in failure messages (found by argument-dependent lookup).
static void PrintTo(const QString& s, std::ostream* os) { *os << '"' << s.toStdString() << '"'; }

namespace {

using dm::test::relClose;
namespace u = dm::units;

class CalculatorsDialogTest : public ::testing::Test {
 protected:
  //! The F-60 blow 26-A inputs of App. B.2 and Table B.1 in US customary units.
  void enterF60Frequencies() {
    m_dialog.setUnitSystem(u::System::US);
    ASSERT_TRUE(m_dialog.setInput("frequencies", "length", 60.5));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "wave-speed", 17000.0));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "capacity", 242.0));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "area", 9.82));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "hammer-cushion", 9300.0));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "transducer-cushion", 7250.0));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "upper-weight", 4.71));
    ASSERT_TRUE(m_dialog.setInput("frequencies", "lower-weight", 1.10));
  }
  double result(const char* calculator, const char* key) const {
    const auto v = m_dialog.resultSi(calculator, key);
    EXPECT_TRUE(v.has_value()) << calculator << " has no result " << key;
    return v.value_or(std::nan(""));
  }
  QLineEdit* lineEdit(const QString& name) const { return m_dialog.findChild<QLineEdit*>(name); }

  dm::CalculatorsDialog m_dialog;  // never shown: everything must work off-screen
};

TEST_F(CalculatorsDialogTest, OffersTheSixCliCalculatorsAsTabs) {
  const QStringList expected{"frequencies", "impact-velocity", "freefall-set", "selection", "damping", "stresses"};
  EXPECT_EQ(m_dialog.calculators(), expected);
  auto* tabs = m_dialog.findChild<QTabWidget*>("calculators");
  ASSERT_NE(tabs, nullptr);
  ASSERT_EQ(tabs->count(), 6);
  EXPECT_EQ(tabs->tabText(3), QString("Pile && hammer selection"));
  EXPECT_TRUE(m_dialog.setCurrentCalculator("damping"));
  EXPECT_EQ(m_dialog.currentCalculator(), QString("damping"));
  EXPECT_EQ(tabs->currentIndex(), 4);
  EXPECT_EQ(m_dialog.fields("freefall-set"), QStringList{"delta-t"});
  EXPECT_TRUE(m_dialog.fields("frequencies").contains("transducer-cushion"));
  // Unknown names are refused, not crashed on.
  EXPECT_FALSE(m_dialog.setInput("no-such", "length", 1.0));
  EXPECT_FALSE(m_dialog.setInput("frequencies", "no-such", 1.0));
  EXPECT_FALSE(m_dialog.compute("no-such"));
  EXPECT_FALSE(m_dialog.setCurrentCalculator("no-such"));
  EXPECT_FALSE(m_dialog.resultSi("no-such", "f1_Hz").has_value());
}

TEST_F(CalculatorsDialogTest, FrequenciesOfF60Blow26AInUsUnits) {
  enterF60Frequencies();
  ASSERT_TRUE(m_dialog.compute("frequencies")) << m_dialog.errorText("frequencies").toStdString();
  EXPECT_TRUE(m_dialog.errorText("frequencies").isEmpty());
  // (B.8): 17,000 / (4 x 60.5) = 70.2 cps, printed 70; (B.10): 99 cps; (B.11), Table B.2: 89 / 398 cps.
  EXPECT_NEAR(result("frequencies", "f1_Hz"), 17000.0 / (4.0 * 60.5), 1e-9);
  EXPECT_NEAR(result("frequencies", "f1_Hz"), 70.0, 0.5);
  EXPECT_NEAR(result("frequencies", "f2_Hz"), 99.0, 0.5);
  EXPECT_NEAR(result("frequencies", "f3_Hz"), 88.6, 0.1);
  EXPECT_NEAR(result("frequencies", "f4_Hz"), 398.3, 0.1);
  // (B.9) with the default quake 0.12 in.
  EXPECT_TRUE(relClose(result("frequencies", "k_s_Npm"), 242.0 / 0.12 * u::kip / u::inch, 1e-12));
  EXPECT_NEAR(result("frequencies", "s"), 7250.0 / 9300.0, 1e-12);
  EXPECT_NEAR(result("frequencies", "r"), 4.71 / 1.10, 1e-12);
  const QStringList keys{"f1_Hz", "k_s_Npm", "f2_Hz", "s", "r", "f3_Hz", "f4_Hz"};
  EXPECT_EQ(m_dialog.resultKeys("frequencies"), keys);
  // Shown in the chosen units.
  EXPECT_EQ(m_dialog.resultText("frequencies", "f1_Hz"), QString("70.25 cps"));
  EXPECT_TRUE(m_dialog.resultText("frequencies", "k_s_Npm").endsWith(" kip/in"));
  EXPECT_EQ(m_dialog.unitLabel("frequencies", "length"), QString("ft"));
  EXPECT_EQ(m_dialog.unitLabel("frequencies", "area"), QString("in\u00B2"));
}

TEST_F(CalculatorsDialogTest, FreeFallSetB7) {
  m_dialog.setUnitSystem(u::System::US);
  ASSERT_TRUE(m_dialog.setInput("freefall-set", "delta-t", 54.0));  // ms in both systems
  ASSERT_TRUE(m_dialog.compute("freefall-set"));
  // u_f = 386 x 0.054^2 / 2 = 0.562 in (standard g: 0.5629 in).
  EXPECT_NEAR(result("freefall-set", "u_f_m") / u::inch, 0.562, 0.001);
  EXPECT_TRUE(relClose(result("freefall-set", "u_f_m"), 0.5 * u::g * 0.054 * 0.054, 1e-12));
  EXPECT_TRUE(m_dialog.resultText("freefall-set", "u_f_m").startsWith("0.5629 in"));
  EXPECT_TRUE(m_dialog.resultText("freefall-set", "u_f_m").endsWith(" in"));
  m_dialog.setUnitSystem(u::System::SI);
  EXPECT_EQ(m_dialog.inputText("freefall-set", "delta-t"), QString("54"));  // time is not converted
  EXPECT_TRUE(m_dialog.resultText("freefall-set", "u_f_m").startsWith("14.3 mm"));
  EXPECT_TRUE(m_dialog.resultText("freefall-set", "u_f_m").endsWith(" mm"));
}

TEST_F(CalculatorsDialogTest, SwitchingUnitsConvertsInputsAndKeepsSiResults) {
  enterF60Frequencies();
  ASSERT_TRUE(m_dialog.compute("frequencies"));
  const QStringList keys = m_dialog.resultKeys("frequencies");
  std::vector<double> us;
  for (const auto& k : keys) us.push_back(*m_dialog.resultSi("frequencies", k));

  m_dialog.setUnitSystem(u::System::SI);
  EXPECT_EQ(m_dialog.unitSystem(), u::System::SI);
  EXPECT_EQ(m_dialog.unitLabel("frequencies", "length"), QString("m"));
  EXPECT_EQ(m_dialog.unitLabel("frequencies", "capacity"), QString("kN"));
  EXPECT_EQ(m_dialog.unitLabel("frequencies", "hammer-cushion"), QString("kN/mm"));
  EXPECT_NEAR(m_dialog.inputText("frequencies", "length").toDouble(), 60.5 * 0.3048, 1e-9);
  EXPECT_NEAR(m_dialog.inputText("frequencies", "wave-speed").toDouble(), 5181.6, 1e-9);
  EXPECT_NEAR(m_dialog.inputText("frequencies", "capacity").toDouble(), 242.0 * u::kip / u::kN, 0.01);
  EXPECT_NEAR(m_dialog.inputText("frequencies", "area").toDouble(), 9.82 * u::in2, 1e-9);
  // The shown results are relabelled, their SI values untouched.
  EXPECT_EQ(m_dialog.resultText("frequencies", "f1_Hz"), QString("70.25 Hz"));
  EXPECT_TRUE(m_dialog.resultText("frequencies", "k_s_Npm").endsWith(" kN/mm"));
  for (int i = 0; i < keys.size(); ++i)
    EXPECT_EQ(*m_dialog.resultSi("frequencies", keys[i]), us[static_cast<std::size_t>(i)]) << keys[i].toStdString();

  // Recomputing from the converted inputs gives the same SI results.
  ASSERT_TRUE(m_dialog.compute("frequencies"));
  for (int i = 0; i < keys.size(); ++i)
    EXPECT_TRUE(relClose(*m_dialog.resultSi("frequencies", keys[i]), us[static_cast<std::size_t>(i)], 1e-12))
        << keys[i].toStdString();

  // Typing the SI numbers by hand gives the same as well (7 significant digits shown).
  ASSERT_TRUE(m_dialog.setInputText("frequencies", "length", "18.4404"));
  ASSERT_TRUE(m_dialog.compute("frequencies"));
  EXPECT_TRUE(relClose(result("frequencies", "f1_Hz"), us[0], 1e-12));

  // Back to US: the original numbers return (no rounding drift from the round trip).
  m_dialog.setUnitSystem(u::System::US);
  EXPECT_EQ(m_dialog.inputText("frequencies", "wave-speed"), QString("17000"));
  EXPECT_EQ(m_dialog.inputText("frequencies", "capacity"), QString("242"));
  EXPECT_EQ(m_dialog.inputText("frequencies", "hammer-cushion"), QString("9300"));
  EXPECT_EQ(m_dialog.inputText("frequencies", "length"), QString("60.5"));
}

TEST_F(CalculatorsDialogTest, UnitComboConvertsAndSignals) {
  auto* combo = m_dialog.findChild<QComboBox*>("units");
  ASSERT_NE(combo, nullptr);
  int changes = 0;
  QObject::connect(&m_dialog, &dm::CalculatorsDialog::unitSystemChanged, [&changes] { ++changes; });
  ASSERT_TRUE(m_dialog.setInput("damping", "wave-speed", 5181.6));
  ASSERT_TRUE(m_dialog.setInputText("damping", "modulus", "not a number"));
  combo->setCurrentIndex(combo->findData(static_cast<int>(u::System::US)));
  EXPECT_EQ(m_dialog.unitSystem(), u::System::US);
  ASSERT_EQ(changes, 1);
  EXPECT_EQ(m_dialog.inputText("damping", "wave-speed"), QString("17000"));
  EXPECT_EQ(m_dialog.inputText("damping", "modulus"), QString("not a number"));  // left for the user to fix
  EXPECT_EQ(m_dialog.unitLabel("damping", "toe-damping"), QString("kip s/ft"));
  // Defaults are shown in the current units too.
  QLineEdit* quake = lineEdit("frequencies/quake");
  ASSERT_NE(quake, nullptr);
  EXPECT_EQ(quake->placeholderText(), QString("default 0.12"));
  m_dialog.setUnitSystem(u::System::SI);
  EXPECT_EQ(combo->currentData().toInt(), static_cast<int>(u::System::SI));
  EXPECT_EQ(changes, 2);
  m_dialog.setUnitSystem(u::System::SI);  // no change, no signal
  EXPECT_EQ(changes, 2);
  EXPECT_EQ(quake->placeholderText(), QString("default 3.048"));
}

TEST_F(CalculatorsDialogTest, BadInputShowsAnErrorNamingTheFieldAndNoResult) {
  enterF60Frequencies();
  ASSERT_TRUE(m_dialog.compute("frequencies"));
  ASSERT_TRUE(m_dialog.resultSi("frequencies", "f1_Hz").has_value());

  // Non-numeric.
  ASSERT_TRUE(m_dialog.setInputText("frequencies", "length", "abc"));
  EXPECT_FALSE(m_dialog.compute("frequencies"));
  const QString error = m_dialog.errorText("frequencies");
  EXPECT_TRUE(error.contains("Pile length L")) << error.toStdString();
  EXPECT_TRUE(error.contains("abc")) << error.toStdString();
  EXPECT_FALSE(m_dialog.resultSi("frequencies", "f1_Hz").has_value());
  EXPECT_TRUE(m_dialog.resultKeys("frequencies").isEmpty());
  // Shown in red in the tab's results area.
  auto* label = m_dialog.findChild<QLabel*>("frequencies/error");
  ASSERT_NE(label, nullptr);
  EXPECT_FALSE(label->isHidden());
  EXPECT_EQ(label->text(), error);
  const QColor color = label->palette().color(QPalette::WindowText);
  EXPECT_GT(color.red(), 150);
  EXPECT_LT(color.green(), 60);
  // Other tabs are not affected.
  EXPECT_TRUE(m_dialog.errorText("freefall-set").isEmpty());

  // The engine's std::invalid_argument message.
  ASSERT_TRUE(m_dialog.setInput("frequencies", "length", -3.0));
  EXPECT_FALSE(m_dialog.compute("frequencies"));
  EXPECT_EQ(m_dialog.errorText("frequencies"), QString("pile length must be finite and > 0"));
  EXPECT_FALSE(m_dialog.resultSi("frequencies", "f1_Hz").has_value());

  // Non-finite numbers, typed or set.
  ASSERT_TRUE(m_dialog.setInputText("frequencies", "length", "inf"));
  EXPECT_FALSE(m_dialog.compute("frequencies"));
  EXPECT_TRUE(m_dialog.errorText("frequencies").startsWith("Pile length L"))
      << m_dialog.errorText("frequencies").toStdString();
  ASSERT_TRUE(m_dialog.setInput("frequencies", "length", std::nan("")));
  EXPECT_FALSE(m_dialog.compute("frequencies"));
  EXPECT_EQ(m_dialog.errorText("frequencies"), QString("Pile length L must be finite"));

  // A missing required input, and an input required by the chosen option (f2 needs A).
  ASSERT_TRUE(m_dialog.setInput("frequencies", "length", 60.5));
  ASSERT_TRUE(m_dialog.setInputText("frequencies", "wave-speed", "  "));
  EXPECT_FALSE(m_dialog.compute("frequencies"));
  EXPECT_EQ(m_dialog.errorText("frequencies"), QString("Wave speed c is required"));
  ASSERT_TRUE(m_dialog.setInput("frequencies", "wave-speed", 17000.0));
  ASSERT_TRUE(m_dialog.setInputText("frequencies", "area", ""));
  EXPECT_FALSE(m_dialog.compute("frequencies"));
  EXPECT_EQ(m_dialog.errorText("frequencies"), QString("Pile area A is required here"));

  // Fixed: the error goes away.
  ASSERT_TRUE(m_dialog.setInput("frequencies", "area", 9.82));
  EXPECT_TRUE(m_dialog.compute("frequencies"));
  EXPECT_TRUE(m_dialog.errorText("frequencies").isEmpty());
  EXPECT_TRUE(label->isHidden());
}

TEST_F(CalculatorsDialogTest, EnterInAnInputComputes) {
  m_dialog.show();  // a hidden dialog ignores its default button, so show it (offscreen)
  ASSERT_TRUE(m_dialog.setCurrentCalculator("freefall-set"));
  QLineEdit* edit = lineEdit("freefall-set/delta-t");
  ASSERT_NE(edit, nullptr);
  int closed = 0;
  QObject::connect(&m_dialog, &QDialog::finished, [&closed] { ++closed; });
  edit->setText("54");
  EXPECT_FALSE(m_dialog.resultSi("freefall-set", "u_f_m").has_value());
  QKeyEvent press(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
  QApplication::sendEvent(edit, &press);
  EXPECT_TRUE(relClose(result("freefall-set", "u_f_m"), 0.5 * u::g * 0.054 * 0.054, 1e-12));
  EXPECT_EQ(closed, 0);  // Enter computes; it does not press the dialog's Close button
}

TEST_F(CalculatorsDialogTest, ImpactVelocityB5AndB6ThesisExample) {
  // Fig. B.2: M_h = 3.51 kip/g loses 2.7 ft/s to precompression; free fall 12.3 ft/s gives max v_h = 9.6 ft/s.
  m_dialog.setUnitSystem(u::System::US);
  const double hFt = std::pow(12.3 * u::ft, 2) / (2.0 * u::g) / u::ft;
  const double impulseKipS = 2.7 * u::ft * (3.51 * u::kip / u::g) / u::kip;
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "drop-height", hFt));
  ASSERT_TRUE(m_dialog.compute("impact-velocity"));
  EXPECT_NEAR(result("impact-velocity", "v_free_mps") / u::ft, 12.3, 1e-9);  // (B.5) alone
  EXPECT_FALSE(m_dialog.resultSi("impact-velocity", "v_diesel_mps").has_value());
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "ram-weight", 3.51));
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "impulse", impulseKipS));
  ASSERT_TRUE(m_dialog.compute("impact-velocity")) << m_dialog.errorText("impact-velocity").toStdString();
  EXPECT_NEAR(impulseKipS, 0.29455, 1e-4);
  EXPECT_NEAR(result("impact-velocity", "v_loss_mps") / u::ft, 2.7, 1e-9);
  EXPECT_NEAR(result("impact-velocity", "v_diesel_mps") / u::ft, 9.6, 1e-9);
  EXPECT_TRUE(m_dialog.resultText("impact-velocity", "v_diesel_mps").endsWith(" ft/s"));
  // (B.6) inputs without an impulse or a record.
  ASSERT_TRUE(m_dialog.setInputText("impact-velocity", "impulse", ""));
  EXPECT_FALSE(m_dialog.compute("impact-velocity"));
  EXPECT_TRUE(m_dialog.errorText("impact-velocity").contains("(B.6)"));
}

TEST_F(CalculatorsDialogTest, ImpactVelocityFromAForceRecord) {
  // F = 10 kN/ms ramp: int_0^3ms F dt = 45 N s; ram 19.6133 kN = 2000 kg.
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "drop-height", 1.5));
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "ram-weight", 19.6133));
  ASSERT_TRUE(
      m_dialog.setInputText("impact-velocity", "force-record", "time_ms,force_kN\n0,0\n1,10\n2,20\n3,30\n4,40\n"));
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "t-a", 3.0));
  ASSERT_TRUE(m_dialog.compute("impact-velocity")) << m_dialog.errorText("impact-velocity").toStdString();
  EXPECT_NEAR(result("impact-velocity", "impulse_Ns"), 45.0, 1e-9);
  EXPECT_NEAR(result("impact-velocity", "v_diesel_mps"), std::sqrt(2.0 * u::g * 1.5) - 45.0 / 2000.0, 1e-6);
  // Without t_a the whole record is integrated: 80 N s.
  ASSERT_TRUE(m_dialog.setInputText("impact-velocity", "t-a", ""));
  ASSERT_TRUE(m_dialog.compute("impact-velocity"));
  EXPECT_NEAR(result("impact-velocity", "impulse_Ns"), 80.0, 1e-9);
  // Switching units converts the force column of the record, not the time column.
  m_dialog.setUnitSystem(u::System::US);
  const QString us = m_dialog.inputText("impact-velocity", "force-record");
  EXPECT_TRUE(us.startsWith("time_ms,force_kN\n0, 0\n1, 2.248")) << us.toStdString();
  ASSERT_TRUE(m_dialog.compute("impact-velocity"));
  EXPECT_NEAR(result("impact-velocity", "impulse_Ns"), 80.0, 1e-7);
  // Both an impulse and a record, and a malformed record line.
  ASSERT_TRUE(m_dialog.setInput("impact-velocity", "impulse", 0.01));
  EXPECT_FALSE(m_dialog.compute("impact-velocity"));
  EXPECT_TRUE(m_dialog.errorText("impact-velocity").contains("not both"));
  ASSERT_TRUE(m_dialog.setInputText("impact-velocity", "impulse", ""));
  ASSERT_TRUE(m_dialog.setInputText("impact-velocity", "force-record", "0, 0\n1\n2, 5"));
  EXPECT_FALSE(m_dialog.compute("impact-velocity"));
  EXPECT_EQ(m_dialog.errorText("impact-velocity"),
            QString("Precompression force F(t), line 2: expected two numbers 't (ms), value'"));
  EXPECT_FALSE(m_dialog.resultSi("impact-velocity", "v_free_mps").has_value());
}

TEST_F(CalculatorsDialogTest, SelectionHandCase41To44) {
  // E = 210 GPa, c = 5,000 m/s, S_0* = 1 MN, max v_A = 3 m/s, A = 0.01 m^2, max v_n = 1 m/s, d_n = 200 kN s/m.
  ASSERT_TRUE(m_dialog.setInput("selection", "modulus", 210.0));
  ASSERT_TRUE(m_dialog.setInput("selection", "wave-speed", 5000.0));
  ASSERT_TRUE(m_dialog.setInput("selection", "capacity", 1000.0));
  EXPECT_FALSE(m_dialog.compute("selection"));  // nothing to select with
  EXPECT_TRUE(m_dialog.errorText("selection").contains("max v_A"));
  ASSERT_TRUE(m_dialog.setInput("selection", "top-velocity", 3.0));
  ASSERT_TRUE(m_dialog.setInput("selection", "area", 0.01));
  ASSERT_TRUE(m_dialog.setInput("selection", "toe-velocity", 1.0));
  ASSERT_TRUE(m_dialog.setInput("selection", "toe-damping", 200.0));
  ASSERT_TRUE(m_dialog.compute("selection")) << m_dialog.errorText("selection").toStdString();
  EXPECT_NEAR(result("selection", "min_area_m2"), 3.968254e-3, 1e-9);         // (4.3)
  EXPECT_NEAR(result("selection", "max_toe_velocity_mps"), 3.6190476, 1e-6);  // (4.1)
  EXPECT_EQ(result("selection", "exceeds_quake"), 1.0);                       // (4.2)
  EXPECT_EQ(m_dialog.resultText("selection", "exceeds_quake"), QString("yes"));
  EXPECT_NEAR(result("selection", "required_area_m2"), 5.7142857e-3, 1e-9);  // (4.4)
  // (4.4) for v_A at A = 0.01: [1 + (5000 / 2.1e9) x 1.2e6] / 2 = 1.9285714 m/s.
  EXPECT_NEAR(result("selection", "required_top_velocity_mps"), 1.9285714, 1e-6);
  // Engine error: 2 max v_A must exceed max v_n.
  ASSERT_TRUE(m_dialog.setInput("selection", "toe-velocity", 7.0));
  EXPECT_FALSE(m_dialog.compute("selection"));
  EXPECT_EQ(m_dialog.errorText("selection"), QString("(4.4) needs 2 max v_A > max v_n"));
}

TEST_F(CalculatorsDialogTest, CriticalDampingF60InUsUnits) {
  m_dialog.setUnitSystem(u::System::US);
  ASSERT_TRUE(m_dialog.setInput("damping", "modulus", 30000.0));
  ASSERT_TRUE(m_dialog.setInput("damping", "area", 9.82));
  ASSERT_TRUE(m_dialog.setInput("damping", "wave-speed", 17000.0));
  ASSERT_TRUE(m_dialog.setInput("damping", "top-velocity", 10.0));
  ASSERT_TRUE(m_dialog.setInput("damping", "resistance", 107.0));
  EXPECT_FALSE(m_dialog.compute("damping"));
  EXPECT_TRUE(m_dialog.errorText("damping").contains("F_A(t_m)"));
  ASSERT_TRUE(m_dialog.setInput("damping", "top-force", 165.0));
  ASSERT_TRUE(m_dialog.compute("damping")) << m_dialog.errorText("damping").toStdString();
  // EA/c = 30,000 ksi x 9.82 in^2 / 17,000 ft/s = 17.33 kip s/ft; (4.9) with 10 ft/s: 173.3 kip.
  EXPECT_NEAR(result("damping", "critical_damping_Nspm") / u::kipPerFtPerS, 30000.0 * 9.82 / 17000.0, 1e-9);
  EXPECT_TRUE(m_dialog.resultText("damping", "critical_damping_Nspm").endsWith(" kip s/ft"));
  EXPECT_NEAR(result("damping", "max_damping_from_velocity_N") / u::kip, 173.29412, 1e-4);
  EXPECT_NEAR(result("damping", "max_damping_from_force_N") / u::kip, 165.0, 1e-9);  // (4.10)
  // Fig. 1.2: 165 vs 107 kip, 58 kip not cancelled.
  EXPECT_NEAR(result("damping", "uncancelled_force_N") / u::kip, 58.0, 1e-9);
}

TEST_F(CalculatorsDialogTest, DrivingStresses411To413) {
  // E/c = 210 GPa / 5,000 m/s = 42 MPa per m/s. L = 20 m, x = 5 m: sigma(t) = E/c [v_A(t - 1 ms) - v_A(t - 7 ms)]
  // for t <= 9 ms. A triangular pulse of 4 m/s at 1 ms (zero from 2 ms) gives +168 MPa at t = 2 ms and
  // -168 MPa (tension, the reflection) at t = 8 ms.
  ASSERT_TRUE(m_dialog.setInput("stresses", "area", 0.01));
  ASSERT_TRUE(m_dialog.setInput("stresses", "delta-2l", 400.0));
  ASSERT_TRUE(m_dialog.compute("stresses")) << m_dialog.errorText("stresses").toStdString();
  EXPECT_NEAR(result("stresses", "toe_stress_bound_Pa"), 400e3 / (2.0 * 0.01), 1e-6);  // (4.11): 20 MPa
  EXPECT_FALSE(m_dialog.resultSi("stresses", "max_stress_4_12_Pa").has_value());
  ASSERT_TRUE(m_dialog.setInput("stresses", "delta-2x", 100.0));
  EXPECT_FALSE(m_dialog.compute("stresses"));
  EXPECT_TRUE(m_dialog.errorText("stresses").contains("v_A(t)"));

  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(25, 0.0, 12e-3), v = Eigen::VectorXd::Zero(25);
  v[1] = 2.0;  // 0.5 ms
  v[2] = 4.0;  // 1 ms
  v[3] = 2.0;
  ASSERT_TRUE(m_dialog.setRecord("stresses", "top-velocity", t, v));
  ASSERT_TRUE(m_dialog.setInput("stresses", "modulus", 210.0));
  ASSERT_TRUE(m_dialog.setInput("stresses", "wave-speed", 5000.0));
  ASSERT_TRUE(m_dialog.setInput("stresses", "length", 20.0));
  ASSERT_TRUE(m_dialog.setInput("stresses", "depth", 5.0));
  ASSERT_TRUE(m_dialog.compute("stresses")) << m_dialog.errorText("stresses").toStdString();
  EXPECT_NEAR(result("stresses", "max_stress_4_12_Pa"), 168e6, 1.0);
  EXPECT_NEAR(result("stresses", "min_stress_4_12_Pa"), -168e6, 1.0);
  // (4.13) as printed: minus (400/2 - 100) kN / 0.01 m^2 = 10 MPa.
  EXPECT_NEAR(result("stresses", "max_stress_4_13_Pa"), 158e6, 1.0);
  EXPECT_NEAR(result("stresses", "min_stress_4_13_Pa"), -178e6, 1.0);
  EXPECT_EQ(m_dialog.resultText("stresses", "max_stress_4_12_Pa"), QString("168 MPa"));

  // US units: the velocity column becomes ft/s, the SI results stay.
  m_dialog.setUnitSystem(u::System::US);
  EXPECT_TRUE(m_dialog.inputText("stresses", "top-velocity").contains("\n1, 13.12335958\n"))
      << m_dialog.inputText("stresses", "top-velocity").toStdString();
  EXPECT_TRUE(m_dialog.resultText("stresses", "max_stress_4_12_Pa").endsWith(" ksi"));
  ASSERT_TRUE(m_dialog.compute("stresses"));
  EXPECT_TRUE(relClose(result("stresses", "max_stress_4_12_Pa"), 168e6, 1e-9));
  EXPECT_TRUE(relClose(result("stresses", "min_stress_4_13_Pa"), -178e6, 1e-9));

  // Below the toe: the engine's message.
  ASSERT_TRUE(m_dialog.setInput("stresses", "depth", 100.0));
  EXPECT_FALSE(m_dialog.compute("stresses"));
  EXPECT_EQ(m_dialog.errorText("stresses"), QString("(4.12): depth x must lie in [0, L]"));
}

TEST_F(CalculatorsDialogTest, FieldsAreTheSpecInputsWithTheSpecDefaults) {
  // The tabs are rendered from core's specs, which `deltamatch-cli calc` renders too.
  auto* tabs = m_dialog.findChild<QTabWidget*>("calculators");
  ASSERT_NE(tabs, nullptr);
  const auto& specs = dm::CalculatorSpec::all();
  ASSERT_EQ(tabs->count(), static_cast<int>(specs.size()));
  for (int i = 0; i < tabs->count(); ++i) {
    const dm::CalculatorSpec& spec = specs[static_cast<std::size_t>(i)];
    const QString id = QString::fromStdString(spec.id());
    EXPECT_EQ(m_dialog.calculators().value(i), id);
    EXPECT_EQ(tabs->tabText(i).replace("&&", "&"), QString::fromStdString(spec.title()));
    QStringList keys;
    for (const auto& in : spec.inputs()) keys << QString::fromStdString(in.key);
    EXPECT_EQ(m_dialog.fields(id), keys);
    for (const auto& in : spec.inputs()) {
      const QString name = id + "/" + QString::fromStdString(in.key);
      const std::string where = name.toStdString();
      const dm::DisplayQuantity q = dm::DisplayQuantity::of(in.quantity);
      EXPECT_EQ(m_dialog.unitLabel(id, QString::fromStdString(in.key)), q.label(u::System::SI)) << where;
      // The label in front of the editor is the spec's.
      QWidget* editor = m_dialog.findChild<QWidget*>(name);
      ASSERT_NE(editor, nullptr) << where;
      QString label;
      for (const auto* l : m_dialog.findChildren<QLabel*>()) {
        if (l->buddy() == editor) label = l->text();
      }
      EXPECT_EQ(label, QString::fromStdString(in.label)) << where;
      if (in.kind == dm::CalculatorInput::Kind::Record) {
        EXPECT_NE(qobject_cast<QPlainTextEdit*>(editor), nullptr) << where;
        continue;
      }
      auto* line = qobject_cast<QLineEdit*>(editor);
      ASSERT_NE(line, nullptr) << where;
      // Empty, with the spec's default (in the display unit), "required" or "optional" as placeholder.
      EXPECT_TRUE(line->text().isEmpty()) << where;
      const QString expected = in.required    ? QString("required")
                               : in.defaultSi ? "default " + QString::number(*in.defaultSi / q.siFactor, 'g', 7)
                                              : QString("optional");
      EXPECT_EQ(line->placeholderText(), expected) << where;
    }
  }
}

TEST_F(CalculatorsDialogTest, AnEmptyDefaultedFieldComputesWithTheSpecDefault) {
  // Selection with d_n left empty equals the spec's evaluate() with d_n left out: the default lives there.
  for (const auto& [key, value] : {std::pair{"modulus", 210.0},
                                   {"wave-speed", 5000.0},
                                   {"capacity", 1000.0},
                                   {"top-velocity", 3.0},
                                   {"toe-velocity", 1.0}})
    ASSERT_TRUE(m_dialog.setInput("selection", key, value));
  ASSERT_TRUE(m_dialog.compute("selection")) << m_dialog.errorText("selection").toStdString();
  dm::CalculatorValues values;
  values.set("modulus", 210e9);
  values.set("wave-speed", 5000.0);
  values.set("capacity", 1e6);
  values.set("top-velocity", 3.0);
  values.set("toe-velocity", 1.0);
  const auto expected = dm::CalculatorSpec::byId("selection").evaluate(values);
  ASSERT_EQ(m_dialog.resultKeys("selection").size(), static_cast<int>(expected.size()));
  for (const auto& r : expected) EXPECT_DOUBLE_EQ(result("selection", r.key.c_str()), r.valueSi) << r.key;
}

}  // namespace

// Issue #20: results to four significant digits (the field data are not known better), and the open pile's data
// filled in where the user typed nothing; a typed value is kept.
TEST_F(CalculatorsDialogTest, PileInputsAreFilledFromTheOpenPileWhereEmpty) {
  m_dialog.setUnitSystem(u::System::US);
  ASSERT_TRUE(m_dialog.setInput("damping", "area", 12.0));  // typed: in^2
  const int filled = m_dialog.fillPileInputs(17.98, 5180.0, 0.006335, 2.1236e11, 7909.0);
  EXPECT_GT(filled, 8);
  EXPECT_NEAR(m_dialog.inputText("frequencies", "length").toDouble(), 17.98 / 0.3048, 1e-4);
  ASSERT_EQ(m_dialog.unitLabel("selection", "modulus"), QString("ksi"));
  EXPECT_NEAR(m_dialog.inputText("selection", "modulus").toDouble() * u::ksi, 2.1236e11, 2.1236e11 * 1e-6);
  EXPECT_EQ(m_dialog.inputText("damping", "area"), QString("12"));  // kept
  // The filled inputs compute: EA/c of the top segment in kip*s/ft.
  ASSERT_TRUE(m_dialog.compute("damping")) << m_dialog.errorText("damping").toStdString();
  ASSERT_TRUE(m_dialog.compute("frequencies") || !m_dialog.errorText("frequencies").isEmpty());
  EXPECT_EQ(m_dialog.fillPileInputs(17.98, 5180.0, 0.006335, 2.1236e11, 7909.0), 0);  // nothing empty any more
}

TEST_F(CalculatorsDialogTest, TheUnitsChoiceCanBeHidden) {
  auto* combo = m_dialog.findChild<QComboBox*>("units");
  ASSERT_NE(combo, nullptr);
  m_dialog.show();
  EXPECT_TRUE(combo->isVisible());
  m_dialog.setUnitsChoiceVisible(false);
  EXPECT_FALSE(combo->isVisible());
  m_dialog.setUnitSystem(u::System::US);  // still switches by code (View -> Units)
  EXPECT_EQ(m_dialog.unitLabel("frequencies", "length"), QString("ft"));
}

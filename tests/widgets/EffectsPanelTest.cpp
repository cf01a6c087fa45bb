// The model effects by hand in the resistance editor (issue 6 §1): data/doctor/lag_steel18.csv hides a
// 0.2 ms lag of the force channel. The editor's computed force must be exactly the doctor's
// (EffectExtension::simulateForce) for the same soil and effects, and undo must restore it bit for bit.
//
// Which soil shows the > 30 % drop of MQ: the automatic N = 10 solution (fitted without the lag) has already
// bent its soil to absorb most of the lag, so ticking signal_lag on it without a refit lowers MQ by only
// about 1.5 % (0.0307 -> 0.0302; asserted below as "lower", not as 30 %). With the generator's soil
// (lag_steel18.truth.json on the N = 10 mesh) the lag is the one thing missing, and MQ drops by about 45 %.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QUndoStack>

#include "diagnose/EffectExtension.h"
#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "units/Units.h"
#include "widgets/EffectsPanel.h"
#include "widgets/InspectionSession.h"
#include "widgets/ResistanceEditor.h"

namespace {

using dm::EffectKind;
using dm::EffectsPanel;
using dm::ResistanceEditor;

struct Lagged {
  dm::BlowSignals blow;
  dm::SoilParameters automatic;
  dm::SoilParameters truth;  //!< the generator's soil (lag_steel18.truth.json) on the N = 10 mesh
};

const Lagged& lagged() {
  static const Lagged data = [] {
    Lagged d;
    d.blow = dm::condition(dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/doctor/lag_steel18.csv"));
    dm::MatchRequest request;
    request.elements = 10;
    d.automatic = dm::matchBlow(d.blow, request).solution.soil;
    // truth.json: shaft 600 kN uniform, damping 0.3 Z; toe 700 kN, damping 0.2 Z; quakes 2.5 mm.
    const int n = 10;
    d.truth = dm::SoilParameters::zeros(n);
    const double z = d.blow.impedance_Nspm;
    for (int e = 0; e < n - 1; ++e) {
      d.truth.ultimate_N(e) = 600e3 / (n - 1);
      d.truth.damping_Nspm(e) = 0.3 * z / (n - 1);
      d.truth.quake_m(e) = 2.5e-3;
    }
    d.truth.ultimate_N(n - 1) = 700e3;
    d.truth.damping_Nspm(n - 1) = 0.2 * z;
    d.truth.quake_m(n - 1) = 2.5e-3;
    return d;
  }();
  return data;
}

std::unique_ptr<ResistanceEditor> makeEditor(bool truthSoil = false) {
  auto editor = std::make_unique<ResistanceEditor>();
  editor->setBlow(lagged().blow, truthSoil ? lagged().truth : lagged().automatic, lagged().blow.precompression_N);
  editor->resize(1600, 1000);
  editor->show();
  QApplication::processEvents();
  return editor;
}

//! The doctor's computed force for the editor's current soil and effects.
Eigen::VectorXd doctorForce(const ResistanceEditor& editor) {
  return dm::EffectExtension::simulateForce(editor.session()->model().forward(), editor.soil(), editor.effects());
}

void expectSameForce(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  const double scale = expected.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-9 * scale);
}

void expectSameQuality(const dm::MatchQuality& a, const dm::MatchQuality& b) {
  EXPECT_EQ(a.quality, b.quality);
  EXPECT_EQ(a.e1, b.e1);
  EXPECT_EQ(a.e2, b.e2);
  EXPECT_EQ(a.e3, b.e3);
}

// With the generator's soil, the lag is the one thing missing: ticking it must remove most of the gap.
TEST(EffectsPanel, TickingTheHiddenSignalLagShrinksTheGapAndUndoRestoresItExactly) {
  auto editor = makeEditor(true);
  EffectsPanel* panel = editor->effectsPanel();
  QUndoStack* stack = editor->session()->undoStack();
  int edits = 0;
  QObject::connect(editor.get(), &ResistanceEditor::solutionEdited, [&] { ++edits; });
  const Eigen::VectorXd force0 = editor->computedForce();
  const dm::MatchQuality q0 = editor->quality();
  ASSERT_TRUE(editor->effects().empty());

  // tau shown in ms; an unticked effect's value is only kept in the panel (no model change, no undo step).
  QDoubleSpinBox* tau = panel->spinBox(EffectKind::SignalLag, 0);
  ASSERT_NE(tau, nullptr);
  EXPECT_EQ(tau->suffix(), QStringLiteral(" ms"));
  EXPECT_EQ(tau->minimum(), -0.5);
  EXPECT_EQ(tau->maximum(), 0.5);
  tau->setValue(0.2);
  EXPECT_EQ(panel->value(EffectKind::SignalLag, 0), 0.2 * dm::units::ms);
  EXPECT_EQ(stack->count(), 0);
  EXPECT_EQ(edits, 0);

  QCheckBox* box = panel->checkBox(EffectKind::SignalLag);
  EXPECT_FALSE(box->toolTip().isEmpty());
  box->click();
  EXPECT_EQ(stack->count(), 1);
  EXPECT_EQ(edits, 1);
  ASSERT_EQ(editor->effects().effects().size(), 1u);
  EXPECT_EQ(editor->effects().signalLag_s(), 0.2e-3);
  const dm::MatchQuality q1 = editor->quality();
  const Eigen::VectorXd force1 = editor->computedForce();
  std::printf("MQ without effect %.5f, with signal_lag(0.2 ms) %.5f (%.1f %% lower)\n", q0.quality, q1.quality,
              100.0 * (1.0 - q1.quality / q0.quality));
  EXPECT_LT(q1.quality, 0.7 * q0.quality);  // more than 30 % lower
  expectSameForce(force1, doctorForce(*editor));
  const dm::ForwardModel& fm = editor->session()->model().forward();
  const dm::MatchQuality doctorQ =
      fm.quality(dm::EffectExtension::simulate(fm, editor->soil(), editor->effects()), editor->effects().signalLag_s());
  EXPECT_NEAR(q1.quality, doctorQ.quality, 1e-12);
  // The result panel follows.
  const auto* mq = editor->findChild<QLabel*>(QStringLiteral("mqValue"));
  ASSERT_NE(mq, nullptr);
  EXPECT_TRUE(mq->text().contains(QString::number(q1.quality, 'f', 4)));
  EXPECT_TRUE(
      editor->findChild<QLabel*>(QStringLiteral("effectsValue"))->text().contains(QStringLiteral("signal_lag")));

  stack->undo();
  EXPECT_EQ(edits, 2);
  EXPECT_TRUE(editor->effects().empty());
  EXPECT_FALSE(box->isChecked());
  EXPECT_TRUE(editor->computedForce() == force0);
  expectSameQuality(editor->quality(), q0);
  EXPECT_EQ(panel->value(EffectKind::SignalLag, 0), 0.2e-3);  // the panel keeps the value for the next tick

  stack->redo();
  EXPECT_TRUE(box->isChecked());
  EXPECT_TRUE(editor->computedForce() == force1);
  expectSameQuality(editor->quality(), q1);
}

TEST(EffectsPanel, OnTheAutomaticSolutionTheLagStillLowersTheGap) {
  auto editor = makeEditor();
  const double q0 = editor->quality().quality;
  editor->effectsPanel()->spinBox(EffectKind::SignalLag, 0)->setValue(0.2);
  editor->effectsPanel()->checkBox(EffectKind::SignalLag)->click();
  const double q1 = editor->quality().quality;
  std::printf("automatic N = 10: MQ without effect %.5f, with signal_lag(0.2 ms) %.5f (%.1f %% lower)\n", q0, q1,
              100.0 * (1.0 - q1 / q0));
  EXPECT_LT(q1, q0);
  expectSameForce(editor->computedForce(), doctorForce(*editor));
}

TEST(EffectsPanel, ChangingAValueOfATickedEffectIsAnUndoStepOnTheSamePath) {
  auto editor = makeEditor();
  EffectsPanel* panel = editor->effectsPanel();
  QUndoStack* stack = editor->session()->undoStack();
  QDoubleSpinBox* tau = panel->spinBox(EffectKind::SignalLag, 0);
  tau->setValue(0.2);
  panel->checkBox(EffectKind::SignalLag)->click();
  const Eigen::VectorXd force1 = editor->computedForce();
  const dm::MatchQuality q1 = editor->quality();
  int edits = 0;
  QObject::connect(editor.get(), &ResistanceEditor::solutionEdited, [&] { ++edits; });

  tau->setValue(0.35);
  EXPECT_EQ(edits, 1);
  EXPECT_EQ(stack->count(), 2);
  EXPECT_EQ(editor->effects().signalLag_s(), 0.35 * dm::units::ms);
  EXPECT_NE(editor->quality().quality, q1.quality);
  expectSameForce(editor->computedForce(), doctorForce(*editor));
  // Arrow steps of the same box merge into that step.
  tau->stepUp();
  EXPECT_EQ(stack->count(), 2);
  EXPECT_NEAR(editor->effects().signalLag_s(), 0.36e-3, 1e-15);

  // A second effect with two parameters (impedance_change) on the same path.
  panel->checkBox(EffectKind::ImpedanceChange)->click();
  EXPECT_EQ(stack->count(), 3);
  ASSERT_EQ(editor->effects().effects().size(), 2u);
  panel->spinBox(EffectKind::ImpedanceChange, 1)->setValue(0.8);
  EXPECT_EQ(editor->effects().effects()[1].values[1], 0.8);
  expectSameForce(editor->computedForce(), doctorForce(*editor));

  stack->undo();
  stack->undo();
  stack->undo();
  EXPECT_EQ(editor->effects().signalLag_s(), 0.2e-3);
  EXPECT_EQ(editor->effects().effects().size(), 1u);
  EXPECT_FALSE(panel->checkBox(EffectKind::ImpedanceChange)->isChecked());
  EXPECT_DOUBLE_EQ(tau->value(), 0.2);
  EXPECT_TRUE(editor->computedForce() == force1);
  expectSameQuality(editor->quality(), q1);
}

TEST(EffectsPanel, ValuesOutsideTheBoundsAreRefused) {
  auto editor = makeEditor();
  EffectsPanel* panel = editor->effectsPanel();
  QUndoStack* stack = editor->session()->undoStack();
  panel->checkBox(EffectKind::DampingDrop)->click();
  ASSERT_EQ(stack->count(), 1);
  QDoubleSpinBox* r = panel->spinBox(EffectKind::DampingDrop, 0);
  EXPECT_EQ(r->minimum(), 0.0);
  EXPECT_EQ(r->maximum(), 0.95);
  r->setValue(1.5);  // the box clamps to its range, the bound of the catalogue
  EXPECT_EQ(r->value(), 0.95);
  EXPECT_EQ(editor->effects().effects()[0].values[0], 0.95);
  r->setValue(-1.0);
  EXPECT_EQ(editor->effects().effects()[0].values[0], 0.0);

  // The session refuses out-of-bounds effects and wrong parameter counts from any caller.
  const dm::ModelEffects before = editor->effects();
  const int count = stack->count();
  EXPECT_FALSE(editor->session()->applyEffects(dm::ModelEffects({{EffectKind::DampingDrop, {1.5}}}), "bad"));
  EXPECT_FALSE(editor->session()->applyEffects(dm::ModelEffects({{EffectKind::SignalLag, {}}}), "bad"));
  EXPECT_FALSE(editor->session()->applyEffects(dm::ModelEffects({{EffectKind::ToeGap, {0.02}}}), "bad"));
  EXPECT_EQ(stack->count(), count);
  EXPECT_EQ(editor->effects().effects()[0].values, before.effects()[0].values);

  // Depth bounds scale with the pile length (0.05 L to 0.95 L, L = 18 m).
  const double L = editor->session()->model().pileLength();
  QDoubleSpinBox* x = panel->spinBox(EffectKind::ImpedanceChange, 0);
  EXPECT_NEAR(x->minimum(), 0.05 * L, 0.005);
  EXPECT_NEAR(x->maximum(), 0.95 * L, 0.005);
  EXPECT_GE(x->minimum(), 0.05 * L - 1e-12);
  EXPECT_LE(x->maximum(), 0.95 * L + 1e-12);
  // Gaps in mm: 0 to 10 mm.
  QDoubleSpinBox* g = panel->spinBox(EffectKind::ToeGap, 0);
  EXPECT_EQ(g->suffix(), QStringLiteral(" mm"));
  EXPECT_EQ(g->maximum(), 10.0);
}

TEST(EffectsPanel, UsUnitsShowTheDepthInFeetAndConvertExactly) {
  auto editor = makeEditor();
  EffectsPanel* panel = editor->effectsPanel();
  QDoubleSpinBox* x = panel->spinBox(EffectKind::ImpedanceChange, 0);
  EXPECT_EQ(x->suffix(), QStringLiteral(" m"));
  const double start = panel->value(EffectKind::ImpedanceChange, 0);
  EXPECT_EQ(start, 0.5 * editor->session()->model().pileLength());  // depths start mid-pile
  editor->setUnitSystem(dm::units::System::US);
  EXPECT_EQ(x->suffix(), QStringLiteral(" ft"));
  EXPECT_NEAR(x->value(), start / dm::units::ft, 0.005);
  EXPECT_EQ(panel->value(EffectKind::ImpedanceChange, 0), start);  // switching units changes no value
  // Lags keep ms in both systems; a toe gap is in inches in US mode (issue #20: it stayed in mm).
  EXPECT_EQ(panel->spinBox(EffectKind::SignalLag, 0)->suffix(), QStringLiteral(" ms"));
  QDoubleSpinBox* g = panel->spinBox(EffectKind::ToeGap, 0);
  EXPECT_EQ(g->suffix(), QStringLiteral(" in"));
  EXPECT_EQ(g->decimals(), 3);
  EXPECT_EQ(g->maximum(), std::floor(0.01 / dm::units::inch * 1000.0 + 1e-6) / 1000.0);  // 10 mm = 0.393 in
  EXPECT_NEAR(g->value(), panel->value(EffectKind::ToeGap, 0) / dm::units::inch, 0.0005);

  panel->checkBox(EffectKind::ImpedanceChange)->click();
  x->setValue(40.0);
  EXPECT_EQ(editor->effects().effects()[0].values[0], 40.0 * dm::units::ft);
  expectSameForce(editor->computedForce(), doctorForce(*editor));
  editor->setUnitSystem(dm::units::System::SI);
  EXPECT_EQ(x->value(), std::round(40.0 * dm::units::ft * 100.0) / 100.0);  // 12.19 m shown
  EXPECT_EQ(editor->effects().effects()[0].values[0], 40.0 * dm::units::ft);
}

// The soil plug (issue #18, section 5) is a row of the editor like every other effect of the catalogue: its mass
// in kg or lb and its dashpot in kN s/m or kip s/ft, converted exactly; ticking it is one undo step, and the
// editor's force is the doctor's with the plug.
TEST(EffectsPanel, ThePlugIsARowWithItsMassAndDashpotInTheUsersUnits) {
  auto editor = makeEditor();
  EffectsPanel* panel = editor->effectsPanel();
  QUndoStack* stack = editor->session()->undoStack();
  ASSERT_NE(panel->checkBox(EffectKind::Plug), nullptr);
  QDoubleSpinBox* m = panel->spinBox(EffectKind::Plug, 0);
  QDoubleSpinBox* c = panel->spinBox(EffectKind::Plug, 1);
  ASSERT_NE(m, nullptr);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(m->suffix(), QStringLiteral(" kg"));
  EXPECT_EQ(c->suffix(), QStringLiteral(" kN s/m"));
  EXPECT_EQ(m->maximum(), 5000.0);
  EXPECT_EQ(c->maximum(), 1000.0);  // 1e6 N s/m
  const int before = stack->count();
  panel->checkBox(EffectKind::Plug)->click();
  EXPECT_EQ(stack->count(), before + 1);
  ASSERT_EQ(editor->effects().effects().size(), 1u);
  EXPECT_EQ(editor->effects().effects()[0].kind, EffectKind::Plug);
  m->setValue(800.0);
  c->setValue(100.0);
  EXPECT_EQ(editor->effects().effects()[0].values[0], 800.0);
  EXPECT_EQ(editor->effects().effects()[0].values[1], 100.0e3);
  expectSameForce(editor->computedForce(), doctorForce(*editor));

  editor->setUnitSystem(dm::units::System::US);
  EXPECT_EQ(m->suffix(), QStringLiteral(" lb"));
  EXPECT_EQ(c->suffix(), QStringLiteral(" kip s/ft"));
  EXPECT_NEAR(m->value(), 800.0 / dm::units::lbm, 0.5);
  EXPECT_NEAR(c->value(), 100.0e3 / dm::units::kipPerFtPerS, 0.05);
  m->setValue(1000.0);
  EXPECT_EQ(editor->effects().effects()[0].values[0], 1000.0 * dm::units::lbm);
  EXPECT_EQ(editor->effects().effects()[0].values[1], 100.0e3);  // switching units changed no value

  // Undo back to the model without the plug.
  stack->setIndex(before);
  EXPECT_TRUE(editor->effects().empty());
}

TEST(EffectsPanel, StartValuesAreNeutralMovedTowardsTheFartherBound) {
  const auto& lag = dm::effectInfo(EffectKind::SignalLag).parameters[0];
  EXPECT_DOUBLE_EQ(EffectsPanel::startValue(lag, 18.0), 0.1e-3);
  const auto& r = dm::effectInfo(EffectKind::DampingDrop).parameters[0];
  EXPECT_DOUBLE_EQ(EffectsPanel::startValue(r, 18.0), 0.95 - 0.2 * 0.95);
  const auto& g = dm::effectInfo(EffectKind::ToeGap).parameters[0];
  EXPECT_DOUBLE_EQ(EffectsPanel::startValue(g, 18.0), 2e-3);
  // Every start value is inside the bounds of its pile.
  for (const dm::EffectInfo& info : dm::effectCatalogue()) {
    dm::ModelEffect e{info.kind, {}};
    for (const auto& p : info.parameters) e.values.push_back(EffectsPanel::startValue(p, 18.0));
    EXPECT_NO_THROW(e.validate(18.0)) << info.name;
  }
}

TEST(EffectsPanel, CollapsesAndRendersAt1600x1000) {
  auto editor = makeEditor();
  EffectsPanel* panel = editor->effectsPanel();
  panel->spinBox(EffectKind::SignalLag, 0)->setValue(0.2);
  panel->checkBox(EffectKind::SignalLag)->click();
  QApplication::processEvents();
  const QImage image = editor->grab().toImage();
  EXPECT_EQ(image.size(), QSize(1600, 1000));
  if (const char* path = std::getenv("DM_EFFECTS_SCREENSHOT")) {
    EXPECT_TRUE(image.save(QString::fromLocal8Bit(path)));
  }
  EXPECT_TRUE(panel->isExpanded());
  panel->setExpanded(false);
  EXPECT_FALSE(panel->isExpanded());
  EXPECT_FALSE(panel->spinBox(EffectKind::SignalLag, 0)->isVisible());
  panel->setExpanded(true);
  EXPECT_TRUE(panel->spinBox(EffectKind::SignalLag, 0)->isVisible());
}

}  // namespace

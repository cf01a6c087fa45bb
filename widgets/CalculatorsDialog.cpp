#include "widgets/CalculatorsDialog.h"

#include <stdexcept>
#include <utility>

#include <QAbstractButton>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSize>
#include <QTabWidget>
#include <QVBoxLayout>

#include "calc/CriticalDamping.h"
#include "calc/FreeFallSet.h"
#include "calc/ImpactVelocity.h"
#include "calc/PileFrequencies.h"
#include "calc/PileSelection.h"
#include "statics/DrivingStresses.h"
#include "widgets/CalculatorField.h"
#include "widgets/CalculatorForm.h"
#include "widgets/DisplayQuantity.h"

namespace dm {

namespace {

// Display units of `deltamatch-cli calc`: SI (m, m/s, kN, ...) or US customary (ft, ft/s, kip, in, ...).
constexpr DisplayQuantity kLength{1.0, "m", units::ft, "ft"};
constexpr DisplayQuantity kSmallLength{1e-3, "mm", units::inch, "in"};
constexpr DisplayQuantity kVelocity{1.0, "m/s", units::ft, "ft/s"};
constexpr DisplayQuantity kForce{units::kN, "kN", units::kip, "kip"};
constexpr DisplayQuantity kArea{1.0, "m^2", units::in2, "in^2"};
constexpr DisplayQuantity kStiffness{units::kN / 1e-3, "kN/mm", units::kip / units::inch, "kip/in"};
constexpr DisplayQuantity kDensity{1.0, "kg/m^3", units::pcf, "lb/ft^3"};
constexpr DisplayQuantity kModulus{1e9, "GPa", units::ksi, "ksi"};
constexpr DisplayQuantity kStress{1e6, "MPa", units::ksi, "ksi"};
constexpr DisplayQuantity kImpulse{units::kN, "kN s", units::kip, "kip s"};
constexpr DisplayQuantity kDamping{units::kN, "kN s/m", units::kipPerFtPerS, "kip s/ft"};
constexpr DisplayQuantity kTime{units::ms, "ms", units::ms, "ms"};
constexpr DisplayQuantity kFrequency{1.0, "Hz", 1.0, "cps"};
constexpr DisplayQuantity kNone{1.0, "", 1.0, ""};

using Kind = CalculatorField::Kind;

CalculatorField value(const char* key, const QString& label, const DisplayQuantity& q, const QString& hint,
                      bool required = false, std::optional<double> defaultSi = std::nullopt) {
  return {QString::fromLatin1(key), label, q, required, defaultSi, hint, Kind::Value};
}

CalculatorField record(const char* key, const QString& label, const DisplayQuantity& q, const QString& hint) {
  return {QString::fromLatin1(key), label, q, false, std::nullopt, hint, Kind::Record};
}

// ---- frequencies (B.8)-(B.11) --------------------------------------------------------------------------

std::vector<CalculatorField> frequencyFields() {
  return {
      value("length", "Pile length L", kLength, "f1 (B.8), f2 (B.10)", true),
      value("wave-speed", "Wave speed c", kVelocity, "f1 (B.8)", true),
      value("capacity", "Ultimate capacity R_u", kForce, "gives k_s (B.9) and f2 (B.10)"),
      value("area", "Pile area A", kArea, "for f2 (B.10)"),
      value("density", "Pile density \u03C1", kDensity, "for f2 (B.10); default steel, 490 lb/ft^3", false,
            490.0 * units::pcf),
      value("quake", "Quake q", kSmallLength, "for k_s (B.9) and f2 (B.10); default 0.12 in", false,
            0.12 * units::inch),
      value("hammer-cushion", "Hammer cushion stiffness k", kStiffness, "gives f3, f4 (B.11)"),
      value("transducer-cushion", "Transducer cushion stiffness k_c", kStiffness, "for f3, f4 (B.11)"),
      value("upper-weight", "Upper weight r m g (ram, anvil)", kForce, "upper mass as weight, for f3, f4 (B.11)"),
      value("lower-weight", "Lower weight m g (capblock, adaptor)", kForce, "lower mass as weight, for f3, f4 (B.11)"),
  };
}

void computeFrequencies(CalculatorForm& c) {
  const double length = c.si("length");
  c.report("f1 = c/(4L), free pile (B.8)", "f1_Hz", pileNaturalFrequency(length, c.si("wave-speed")), kFrequency);
  if (c.has("capacity")) {
    const double ru = c.si("capacity"), q = c.si("quake");
    c.report("k_s = R_u/q, soil stiffness (B.9)", "k_s_Npm", soilStiffness(ru, q), kStiffness);
    c.report("f2, pile mass on soil spring (B.10)", "f2_Hz",
             soilPileFrequency(ru, q, c.si("area"), length, c.si("density")), kFrequency);
  }
  if (c.has("hammer-cushion") || c.has("transducer-cushion") || c.has("upper-weight") || c.has("lower-weight")) {
    HammerCushionSystem sys;
    sys.upperMass_kg = c.si("upper-weight") / units::g;
    sys.lowerMass_kg = c.si("lower-weight") / units::g;
    sys.cushionStiffness_Npm = c.si("hammer-cushion");
    sys.transducerStiffness_Npm = c.si("transducer-cushion");
    const auto f = sys.frequencies();
    c.report("s = k_c/k", "s", sys.transducerStiffness_Npm / sys.cushionStiffness_Npm, kNone);
    c.report("r = m1/m2", "r", sys.upperMass_kg / sys.lowerMass_kg, kNone);
    c.report("f3, hammer/cushion 2-DOF, mode 1 (B.11)", "f3_Hz", f[0], kFrequency);
    c.report("f4, hammer/cushion 2-DOF, mode 2 (B.11)", "f4_Hz", f[1], kFrequency);
  }
}

// ---- impact-velocity (B.5), (B.6) ----------------------------------------------------------------------

std::vector<CalculatorField> impactFields() {
  return {
      value("drop-height", "Ram drop height h", kLength, "max v_h = sqrt(2 h g) (B.5)", true),
      value("ram-weight", "Ram weight M_h g", kForce, "for (B.6)"),
      value("impulse", "Precompression impulse \u222B F dt", kImpulse,
            "int_0^t_a F dt of the precompression force (for B.6); or give the force record"),
      record("force-record", "Precompression force F(t)", kForce,
             "the precompression force, integrated to t_a (for B.6); or give the impulse"),
      value("t-a", "Start t_a of the dynamic record", kTime, "on the force record's time axis (default: its end)"),
  };
}

void computeImpactVelocity(CalculatorForm& c) {
  const double h = c.si("drop-height");
  c.report("max v_h = sqrt(2 h g), free fall (B.5)", "v_free_mps", freeFallImpactVelocity(h), kVelocity);
  const bool haveImpulse = c.has("impulse"), haveRecord = c.has("force-record");
  if (haveImpulse && haveRecord)
    throw std::invalid_argument("give the precompression impulse or the force record, not both");
  if (!haveImpulse && !haveRecord) {
    if (c.has("ram-weight") || c.has("t-a"))
      throw std::invalid_argument("(B.6) needs the precompression impulse or the force record");
    return;
  }
  const double ramMass = c.si("ram-weight") / units::g;
  double impulse = 0.0;
  if (haveImpulse) {
    impulse = c.si("impulse");
  } else {
    Eigen::VectorXd t, f;
    c.recordSi("force-record", t, f);
    impulse = forceImpulse(t, f, c.has("t-a") ? c.si("t-a") : t[t.size() - 1]);
  }
  c.report("int F dt, precompression impulse", "impulse_Ns", impulse, kImpulse);
  c.report("velocity lost to precompression", "v_loss_mps", impulse / ramMass, kVelocity);
  c.report("max v_h, Diesel with precompression (B.6)", "v_diesel_mps", dieselImpactVelocity(h, ramMass, impulse),
           kVelocity);
}

// ---- freefall-set (B.7) --------------------------------------------------------------------------------

std::vector<CalculatorField> freefallFields() {
  return {value("delta-t", "Time \u0394T between piston and cylinder impacts", kTime, "u_f = g dT^2 / 2 (B.7)", true)};
}

void computeFreefallSet(CalculatorForm& c) {
  c.report("u_f = g dT^2 / 2 (B.7)", "u_f_m", freeFallSet(c.si("delta-t")), kSmallLength);
}

// ---- selection (4.1)-(4.4) -----------------------------------------------------------------------------

std::vector<CalculatorField> selectionFields() {
  return {
      value("modulus", "Pile modulus E", kModulus, "(4.1)-(4.4)", true),
      value("wave-speed", "Wave speed c", kVelocity, "(4.1)-(4.4)", true),
      value("capacity", "Desired ultimate capacity S_0*", kForce, "(4.1)-(4.4)", true),
      value("top-velocity", "Max pile top velocity max v_A", kVelocity, "gives (4.3); with A (4.1), (4.2)"),
      value("area", "Pile area A", kArea, "for (4.1), (4.2); with max v_n the hammer for (4.4)"),
      value("toe-velocity", "Desired max toe velocity max v_n", kVelocity, "for (4.4)"),
      value("toe-damping", "Toe damping d_n", kDamping, "for (4.4); default 0", false, 0.0),
  };
}

void computeSelection(CalculatorForm& c) {
  const double e = c.si("modulus"), wave = c.si("wave-speed"), s0 = c.si("capacity");
  const double dn = c.si("toe-damping");
  bool any = false;
  if (c.has("top-velocity")) {
    const double va = c.si("top-velocity");
    c.report("min area A > (c/2E) S0*/max v_A (4.3)", "min_area_m2", PileSelection::minimumArea(s0, va, e, wave),
             kArea);
    any = true;
    if (c.has("area")) {
      const double a = c.si("area");
      c.report("max v_n = 2 max v_A - (c/EA) S0 (4.1)", "max_toe_velocity_mps",
               PileSelection::maxToeVelocity(va, s0, e, a, wave), kVelocity);
      c.note("2 max v_A > (c/EA) S0* (4.2)", "exceeds_quake", PileSelection::exceedsQuake(va, s0, e, a, wave));
    }
    if (c.has("toe-velocity")) {
      c.report("required area A (4.4)", "required_area_m2",
               PileSelection::requiredArea(s0, dn, c.si("toe-velocity"), va, e, wave), kArea);
    }
  }
  if (c.has("area") && c.has("toe-velocity")) {
    c.report("required max v_A, (4.4) solved for v_A", "required_top_velocity_mps",
             PileSelection::requiredTopVelocity(s0, dn, c.si("toe-velocity"), e, c.si("area"), wave), kVelocity);
    any = true;
  }
  if (!any) throw std::invalid_argument("give max v_A, or the area A with max v_n");
}

// ---- damping (4.9), (4.10) -----------------------------------------------------------------------------

std::vector<CalculatorField> dampingFields() {
  return {
      value("modulus", "Pile modulus E", kModulus, "critical d_n = EA/c", true),
      value("area", "Pile area A", kArea, "critical d_n = EA/c", true),
      value("wave-speed", "Wave speed c", kVelocity, "critical d_n = EA/c", true),
      value("toe-damping", "Toe damping d_n", kDamping, "gives d_n c/EA (Table 4.1)"),
      value("top-velocity", "Max pile top velocity max v_A", kVelocity, "gives max D_n (4.9)"),
      value("top-force", "Pile top force F_A(t_m)", kForce, "gives max D_n (4.10)"),
      value("resistance", "S_0 + max D from analysis", kForce, "compared with F_A(t_m)"),
  };
}

void computeDamping(CalculatorForm& c) {
  const double e = c.si("modulus"), a = c.si("area"), wave = c.si("wave-speed");
  c.report("critical d_n = EA/c", "critical_damping_Nspm", CriticalDamping::coefficient(e, a, wave), kDamping);
  if (c.has("toe-damping"))
    c.report("d_n / (EA/c) (Table 4.1)", "damping_ratio", CriticalDamping::ratio(c.si("toe-damping"), e, a, wave),
             kNone);
  if (c.has("top-velocity"))
    c.report("max D_n = max v_A EA/c (4.9)", "max_damping_from_velocity_N",
             CriticalDamping::maxDampingForce(c.si("top-velocity"), e, a, wave), kForce);
  if (c.has("top-force")) {
    const double fa = c.si("top-force");
    c.report("max D_n = F_A(t_m) (4.10)", "max_damping_from_force_N", CriticalDamping::maxDampingForceFromTopForce(fa),
             kForce);
    if (c.has("resistance"))
      c.report("F_A(t_m) - (S_0 + max D), uncancelled", "uncancelled_force_N",
               CriticalDamping::uncancelledImpactForce(fa, c.si("resistance")), kForce);
  } else if (c.has("resistance")) {
    throw std::invalid_argument("S_0 + max D needs the pile top force F_A(t_m)");
  }
}

// ---- stresses (4.11)-(4.13) ----------------------------------------------------------------------------

std::vector<CalculatorField> stressFields() {
  return {
      value("area", "Pile area A", kArea, "(4.11), (4.13)", true),
      value("delta-2l", "Measured \u0394(t_m + 2L/c)", kForce, "toe stress bound (4.11); (4.13)", true),
      value("modulus", "Pile modulus E", kModulus, "for (4.12), (4.13)"),
      value("wave-speed", "Wave speed c", kVelocity, "for (4.12), (4.13)"),
      value("length", "Pile length L", kLength, "for (4.12), (4.13)"),
      value("depth", "Depth x below the top", kLength, "for (4.12), (4.13); 0 <= x <= L"),
      record("top-velocity", "Top velocity v_A(t)", kVelocity,
             "pile top velocity from impact on (t = 0 at impact): gives (4.12)"),
      value("delta-2x", "Measured \u0394(t_m + 2x/c)", kForce, "with v_A(t) and x < L: gives (4.13)"),
  };
}

void computeStresses(CalculatorForm& c) {
  // The formulas assume a uniform pile (E, A, c constant), as in the CLI.
  const double area = c.si("area"), deltaTip = c.si("delta-2l");
  c.report("toe stress bound Delta/(2A) (4.11)", "toe_stress_bound_Pa",
           DrivingStresses::toeCompressionBound(deltaTip, area), kStress);
  if (!c.has("top-velocity")) {
    if (c.has("delta-2x")) throw std::invalid_argument("(4.13) needs the top velocity v_A(t)");
    return;
  }
  const double e = c.si("modulus"), wave = c.si("wave-speed"), length = c.si("length"), depth = c.si("depth");
  Eigen::VectorXd t, v;
  c.recordSi("top-velocity", t, v);
  const Eigen::VectorXd s12 = DrivingStresses::freePileStress(t, v, depth, length, wave, e);
  if (s12.size() == 0) throw std::invalid_argument("(4.12): the top velocity record starts after (2L + x)/c");
  c.report("largest sigma, no resistance (4.12)", "max_stress_4_12_Pa", s12.maxCoeff(), kStress);
  c.report("smallest sigma, no resistance (4.12)", "min_stress_4_12_Pa", s12.minCoeff(), kStress);
  if (c.has("delta-2x")) {
    const Eigen::VectorXd s13 =
        DrivingStresses::stressWithResistance(t, v, depth, length, wave, e, area, deltaTip, c.si("delta-2x"));
    c.report("largest sigma, with resistance (4.13)", "max_stress_4_13_Pa", s13.maxCoeff(), kStress);
    c.report("smallest sigma, with resistance (4.13)", "min_stress_4_13_Pa", s13.minCoeff(), kStress);
  }
}

}  // namespace

CalculatorsDialog::CalculatorsDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Field calculators"));
  auto* top = new QVBoxLayout(this);

  auto* unitsRow = new QHBoxLayout;
  auto* unitsLabel = new QLabel(tr("&Units:"), this);
  m_units = new QComboBox(this);
  m_units->setObjectName(QStringLiteral("units"));
  m_units->addItem(tr("SI (m, kN, MPa)"), static_cast<int>(units::System::SI));
  m_units->addItem(tr("US customary (ft, kip, ksi)"), static_cast<int>(units::System::US));
  unitsLabel->setBuddy(m_units);
  unitsRow->addWidget(unitsLabel);
  unitsRow->addWidget(m_units);
  unitsRow->addStretch(1);
  top->addLayout(unitsRow);

  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName(QStringLiteral("calculators"));
  m_tabs->setUsesScrollButtons(false);  // all six titles stay visible
  top->addWidget(m_tabs, 1);
  const auto add = [this](const char* name, const QString& title, const QString& description,
                          std::vector<CalculatorField> fields, CalculatorForm::Compute compute) {
    auto* form = new CalculatorForm(QString::fromLatin1(name), description, std::move(fields), std::move(compute));
    m_forms.push_back(form);
    m_tabs->addTab(form, title);
  };
  add("frequencies", tr("Frequencies"),
      tr("Frequencies that can appear on the pile head record (App. B.2): the free pile f1 = c/(4L) (B.8); with "
         "R_u and A the pile mass on the soil spring k_s = R_u/q (B.9), f2 (B.10); with the four hammer/cushion "
         "values the two modes f3, f4 of the 2-DOF system (B.11)."),
      frequencyFields(), computeFrequencies);
  add("impact-velocity", tr("Impact velocity"),
      tr("Hammer impact velocity (App. B.1): free fall max v_h = sqrt(2 h g) (B.5); with the ram weight and the "
         "precompression impulse (or the force record, integrated to t_a) the Diesel hammer's velocity (B.6)."),
      impactFields(), computeImpactVelocity);
  add("freefall-set", tr("Free-fall set"),
      tr("Set from the free fall of a single acting Diesel hammer's cylinder between the piston impact and its "
         "own impact, \u0394T apart in the record: u_f = g \u0394T\u00B2/2 (B.7)."),
      freefallFields(), computeFreefallSet);
  add("selection", tr("Pile && hammer selection"),
      tr("Pile and hammer selection (Ch. IV.1 (ii)): with max v_A the area bound (4.3); with A also the toe "
         "velocity (4.1) and the set condition (4.2); with max v_n the required area (4.4), and with A and "
         "max v_n the required top velocity ((4.4) solved for max v_A)."),
      selectionFields(), computeSelection);
  add("damping", tr("Critical damping"),
      tr("Critical toe damping d_n = EA/c (Ch. IV.1 (iii)), the damping ratio of Table (4.1), the maximum toe "
         "damping force from max v_A (4.9) or F_A(t_m) (4.10), and the part of F_A(t_m) not cancelled by the "
         "resistance S_0 + max D."),
      dampingFields(), computeDamping);
  add("stresses", tr("Driving stresses"),
      tr("Driving stresses (Ch. IV.1 (iv)), compression positive: the toe stress bound \u0394(t_m + 2L/c)/(2A) "
         "(4.11); with E, c, L, x and the top velocity v_A(t) the extreme stresses at depth x without resistance "
         "(4.12), and with \u0394(t_m + 2x/c) with resistance (4.13)."),
      stressFields(), computeStresses);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  // Enter belongs to the calculators (compute), not to closing the dialog.
  for (QAbstractButton* b : buttons->buttons())
    if (auto* push = qobject_cast<QPushButton*>(b)) {
      push->setAutoDefault(false);
      push->setDefault(false);
    }
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  top->addWidget(buttons);

  connect(m_units, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int index) { setUnitSystem(static_cast<units::System>(m_units->itemData(index).toInt())); });
  resize(sizeHint().expandedTo(QSize(1100, 600)));
}

CalculatorsDialog::~CalculatorsDialog() = default;

QStringList CalculatorsDialog::calculators() const {
  QStringList names;
  for (const auto* f : m_forms) names << f->name();
  return names;
}

QStringList CalculatorsDialog::fields(const QString& calculator) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QStringList() : f->fieldKeys();
}

void CalculatorsDialog::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  {
    const QSignalBlocker block(m_units);
    m_units->setCurrentIndex(m_units->findData(static_cast<int>(system)));
  }
  for (auto* f : m_forms) f->setUnitSystem(system);
  Q_EMIT unitSystemChanged(system);
}

bool CalculatorsDialog::setCurrentCalculator(const QString& calculator) {
  CalculatorForm* f = form(calculator);
  if (f == nullptr) return false;
  m_tabs->setCurrentWidget(f);
  return true;
}

QString CalculatorsDialog::currentCalculator() const {
  const auto* f = qobject_cast<const CalculatorForm*>(m_tabs->currentWidget());
  return f == nullptr ? QString() : f->name();
}

bool CalculatorsDialog::setInput(const QString& calculator, const QString& field, double valueInDisplayUnits) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->setInput(field, valueInDisplayUnits);
}

bool CalculatorsDialog::setInputText(const QString& calculator, const QString& field, const QString& text) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->setInputText(field, text);
}

bool CalculatorsDialog::setRecord(const QString& calculator, const QString& field,
                                  const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                  const Eigen::Ref<const Eigen::VectorXd>& valuesSi) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->setRecord(field, t_s, valuesSi);
}

QString CalculatorsDialog::inputText(const QString& calculator, const QString& field) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->inputText(field);
}

QString CalculatorsDialog::unitLabel(const QString& calculator, const QString& field) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->unitLabel(field);
}

bool CalculatorsDialog::compute(const QString& calculator) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->compute();
}

std::optional<double> CalculatorsDialog::resultSi(const QString& calculator, const QString& key) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? std::nullopt : f->resultSi(key);
}

QStringList CalculatorsDialog::resultKeys(const QString& calculator) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QStringList() : f->resultKeys();
}

QString CalculatorsDialog::resultText(const QString& calculator, const QString& key) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->resultText(key);
}

QString CalculatorsDialog::errorText(const QString& calculator) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->errorText();
}

CalculatorForm* CalculatorsDialog::form(const QString& calculator) const {
  for (auto* f : m_forms)
    if (f->name() == calculator) return f;
  return nullptr;
}

}  // namespace dm

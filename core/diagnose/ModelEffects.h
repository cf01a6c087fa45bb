#pragma once
//! \file ModelEffects.h
//! The effects the discrepancy workflow can add to the thesis's model (Ch. IV.2, App. B, App. C), each
//! with its parameters, as one value type used by the forward model, the generator, the CLI and the GUI.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pile/LumpedPile.h"
#include "pile/PileModel.h"
#include "soil/ExtendedSoilLaw.h"
#include "soil/SoilModel.h"
#include "units/Units.h"

namespace dm {

//! The effect catalogue. The names (toString) are the ones the CLI, the JSON and the GUI use.
enum class EffectKind {
  SignalLag,         //!< signal_lag: the measured force lags the true force by tau
  DampingDrop,       //!< damping_drop: d becomes r d once the local velocity has passed its maximum
  UnloadingQuake,    //!< unloading_quake: unloading/reloading stiffness S0/(C q)
  Hardening,         //!< hardening: beyond the quake the resistance rises with stiffness h S0/q
  ToeGap,            //!< toe_gap: the toe acts on u_toe - g, only once u_toe > g
  ImpedanceChange,   //!< impedance_change: from depth x down, EA/c is ratio x nominal
  SmithDamping,      //!< smith_damping: D = J S(t) v with J = d/S0 (Smith's R_s (1 + J v))
  RadiationDamping,  //!< radiation_damping: soil mass and support damper behind the skin
  ResidualForce,     //!< residual_force: locked-in toe force balanced by negative skin friction
  Plug               //!< plug: a soil plug mass (and dashpot) moving with the toe (PilePlug)
};

//! One parameter of an effect: name, unit, bounds and the scale the optimizer moves it on.
struct EffectParameter {
  std::string name;
  std::string unit;    //!< SI
  double lower = 0.0;  //!< bounds (for depths: fractions of L, converted by EffectInfo::bounds)
  double upper = 0.0;
  double scale = 1.0;          //!< optimizer variable = value / scale
  bool depthFraction = false;  //!< bounds are fractions of the pile length
  double neutral = 0.0;        //!< the value at which the effect does nothing (or least), same units as bounds
  std::string plausible;       //!< plausible range in words, for the explanation
  //! Points of the start-value scan as fractions of [lower, upper]; empty: an even interior grid.
  std::vector<double> scan;
  //! Fitted values closer than this to neutral are immaterial (within the uncertainty of pile and soil
  //! data): an effect is only named when some parameter is farther from neutral. 0: any value counts.
  double negligible = 0.0;
};

//! Catalogue entry of an effect.
struct EffectInfo {
  EffectKind kind;
  std::string name;         //!< e.g. "signal_lag"
  std::string description;  //!< one line of physics
  std::vector<EffectParameter> parameters;
  std::string windowHint;  //!< where on the record the effect shows
  std::string fieldCheck;  //!< what a user should check in the field
  //! Bounds of the parameters for a pile \p length_m long.
  void bounds(double length_m, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
};

//! \p value of parameter \p p with its unit as an engineer reads it: lags in ms, gaps in mm, else SI.
std::string formatEffectValue(double value, const EffectParameter& p, units::System system = units::System::SI);

//! Every effect in catalogue order.
const std::vector<EffectInfo>& effectCatalogue();
//! Catalogue entry of \p kind.
const EffectInfo& effectInfo(EffectKind kind);
//! "signal_lag", ...
const char* toString(EffectKind kind);
//! Inverse of toString; throws std::invalid_argument listing the known names.
EffectKind parseEffectKind(const std::string& name);

//! An effect with its parameter values (SI, in the order of EffectInfo::parameters).
struct ModelEffect {
  EffectKind kind = EffectKind::SignalLag;
  std::vector<double> values;
  //! Checks the value count and the bounds for a pile \p length_m long; throws std::invalid_argument.
  void validate(double length_m) const;
  //! False when every parameter that has a negligible range lies within it of the neutral value.
  [[nodiscard]] bool material(double length_m) const;
};

//! What an effect needs to know about the pile and the soil to set one element's law.
struct EffectLawContext {
  double pileMass_kg = 0.0;     //!< pile mass the law acts on (radiation damping)
  double supportRate_ps = 0.0;  //!< c/L of the pile (radiation damping)
  double toeUltimate_N = 0.0;   //!< S_{n,0} (residual force)
  double skinUltimate_N = 0.0;  //!< sum of the skin S_{i,0} (residual force)
};

//! Applies \p effect to the law parameters \p law of one element (no-op for signal_lag and
//! impedance_change, which act on the comparison and the pile).
void applyEffect(const ModelEffect& effect, const EffectLawContext& context, ExtendedSoilParams& law);

//! The effects added to the base model, applied in order.
class ModelEffects {
 public:
  ModelEffects() = default;
  explicit ModelEffects(std::vector<ModelEffect> effects) : m_effects(std::move(effects)) {}
  void add(ModelEffect e) { m_effects.push_back(std::move(e)); }
  [[nodiscard]] const std::vector<ModelEffect>& effects() const { return m_effects; }
  [[nodiscard]] bool empty() const { return m_effects.empty(); }
  [[nodiscard]] bool has(EffectKind kind) const;
  //! Total signal lag tau, s (0 without signal_lag).
  [[nodiscard]] double signalLag_s() const;
  //! The pile below the gauges with impedance_change and plug applied (the nominal pile without them).
  [[nodiscard]] PileModel pile(const PileModel& nominal) const;
  //! True when some effect changes the pile below the gauges (impedance_change, plug).
  [[nodiscard]] bool changesPile() const;
  //! True when some effect changes the soil laws.
  [[nodiscard]] bool changesSoil() const;
  //! True when some effect changes the response to a slow, monotonic top load (hardening, toe_gap,
  //! residual_force, impedance_change), which the static analysis (App. A2: elastic-plastic springs on the
  //! nominal pile) does not model. The other effects act on the blow only (lag, damping, unloading).
  [[nodiscard]] bool changesStatics() const;
  //! Law parameters of pile-mesh mass \p i of \p n (the last is the toe) for the standard parameters
  //! \p mesh (soil on the pile mesh), with the effects applied. Radiation damping: soil mass mass_ratio x
  //! \p pileMass_kg, support damper support x \p pileMass_kg x \p supportRate_ps (c/L of the pile).
  [[nodiscard]] ExtendedSoilParams lawParameters(const SoilParameters& mesh, int i, double pileMass_kg,
                                                 double supportRate_ps) const;
  //! The soil model on \p pile (the lumped pile the soil \p mesh is given on), ExtendedSoilLaw wherever
  //! there is soil. The radiation support damper is support x (mass) x c/L. \p lockedIn_N (one per mesh
  //! point, or empty): the residual forces of RSA, added to residual_force's and held by ExtendedSoilParams::lockIn.
  [[nodiscard]] SoilModel soilModel(const SoilParameters& mesh, const LumpedPile& pile,
                                    const Eigen::VectorXd& lockedIn_N = {}) const;
  //! "signal_lag(tau = 0.2 ms) + ..." for messages; "none" when empty.
  [[nodiscard]] std::string describe() const;

 private:
  std::vector<ModelEffect> m_effects;
};

}  // namespace dm

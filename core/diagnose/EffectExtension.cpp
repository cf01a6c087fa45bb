#include "diagnose/EffectExtension.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace dm {

namespace {

// The forward model of the pile with impedance_change or plug applied, or none when the pile is nominal.
std::optional<ForwardModel> changedPileModel(const ForwardModel& base, const ModelEffects& effects) {
  if (!effects.changesPile()) return std::nullopt;
  BlowSignals blow = base.blow();
  blow.pile = effects.pile(base.blow().pile);  // Z and L/c of the record stay the nominal ones
  ForwardModelParams params = base.params();
  // x is fitted: the model must move with it
  if (effects.has(EffectKind::ImpedanceChange)) params.blendSegmentBoundaries = true;
  return ForwardModel(blow, params);
}

SoilModel effectSoil(const ForwardModel& fm, const SoilParameters& soil, const ModelEffects& effects) {
  if (!effects.changesSoil()) return fm.soilModel(soil);
  return effects.soilModel(fm.pileMeshParameters(soil), fm.pile(), fm.params().lockedIn_N);
}

}  // namespace

EffectExtension::EffectExtension(const ForwardModel& base, std::vector<EffectKind> kinds, ModelEffects fixed,
                                 double zeroLineBound_mps2)
    : m_base(base), m_kinds(std::move(kinds)), m_fixed(std::move(fixed)), m_zeroLineBound(zeroLineBound_mps2) {
  if (!(m_zeroLineBound >= 0.0) || !std::isfinite(m_zeroLineBound))
    throw std::invalid_argument("zero-line bound must be finite and >= 0");
  for (const ModelEffect& e : m_fixed.effects()) e.validate(base.blow().pile.length());
  const double L = base.blow().pile.length();
  std::vector<double> lo, hi, sc;
  for (EffectKind k : m_kinds) {
    const EffectInfo& info = effectInfo(k);
    Eigen::VectorXd l, u;
    info.bounds(L, l, u);
    for (std::size_t j = 0; j < info.parameters.size(); ++j) {
      const double s = info.parameters[j].scale;
      lo.push_back(l(static_cast<Eigen::Index>(j)) / s);
      hi.push_back(u(static_cast<Eigen::Index>(j)) / s);
      sc.push_back(s);
    }
  }
  if (m_zeroLineBound > 0.0) {
    lo.push_back(-1.0);
    hi.push_back(1.0);
    sc.push_back(m_zeroLineBound);
  }
  m_lower = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
  m_upper = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
  m_scale = Eigen::Map<Eigen::VectorXd>(sc.data(), static_cast<Eigen::Index>(sc.size()));
}

ModelEffects EffectExtension::effects(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != m_lower.size()) throw std::invalid_argument("effect unknowns have the wrong size");
  ModelEffects out = m_fixed;
  Eigen::Index k = 0;
  for (EffectKind kind : m_kinds) {
    ModelEffect e{kind, {}};
    for (std::size_t j = 0; j < effectInfo(kind).parameters.size(); ++j, ++k)
      e.values.push_back(std::clamp(x(k), m_lower(k), m_upper(k)) * m_scale(k));
    out.add(e);
  }
  return out;
}

double EffectExtension::zeroLine(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (m_zeroLineBound <= 0.0) return 0.0;
  if (x.size() != m_lower.size()) throw std::invalid_argument("effect unknowns have the wrong size");
  const Eigen::Index k = x.size() - 1;
  return std::clamp(x(k), m_lower(k), m_upper(k)) * m_scale(k);
}

Eigen::VectorXd EffectExtension::unknowns(const ModelEffects& effects, double zeroLine_mps2) const {
  if (effects.effects().size() != m_kinds.size()) throw std::invalid_argument("effects do not match the extension");
  Eigen::VectorXd x(m_lower.size());
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < m_kinds.size(); ++i) {
    const ModelEffect& e = effects.effects()[i];
    if (e.kind != m_kinds[i]) throw std::invalid_argument("effects do not match the extension");
    for (double v : e.values) {
      x(k) = v / m_scale(k);
      ++k;
    }
  }
  if (m_zeroLineBound > 0.0) x(k) = std::clamp(zeroLine_mps2 / m_zeroLineBound, -1.0, 1.0);
  return x;
}

Eigen::VectorXd EffectExtension::simulateForce(const ForwardModel& base, const SoilParameters& soil,
                                               const ModelEffects& effects, double zeroLine_mps2) {
  const std::optional<ForwardModel> changed = changedPileModel(base, effects);
  const ForwardModel& fm = changed ? *changed : base;
  return fm.simulateForce(effectSoil(fm, soil, effects), effects.signalLag_s(), zeroLine_mps2);
}

SolverResult EffectExtension::simulate(const ForwardModel& base, const SoilParameters& soil,
                                       const ModelEffects& effects, double zeroLine_mps2) {
  const std::optional<ForwardModel> changed = changedPileModel(base, effects);
  const ForwardModel& fm = changed ? *changed : base;
  return fm.simulate(effectSoil(fm, soil, effects), zeroLine_mps2);
}

Eigen::VectorXd EffectExtension::simulateForce(const SoilParameters& soil,
                                               const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return simulateForce(m_base, soil, effects(x), zeroLine(x));
}

SolverResult EffectExtension::simulate(const SoilParameters& soil, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return simulate(m_base, soil, effects(x), zeroLine(x));
}

MatchQuality EffectExtension::quality(const SolverResult& result, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return m_base.quality(result, effects(x).signalLag_s());
}

}  // namespace dm

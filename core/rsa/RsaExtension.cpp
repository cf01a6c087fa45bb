#include "rsa/RsaExtension.h"

#include <stdexcept>

#include "rsa/ResidualAnalysis.h"

namespace dm {

RsaExtension::RsaExtension(const ForwardModel& base, const ForwardModel& stateModel, ModelEffects effects,
                           Eigen::VectorXd start, int blows)
    : m_base(base), m_state(stateModel), m_effects(std::move(effects)), m_start(std::move(start)), m_blows(blows) {
  if (blows < 1 || blows > 100) throw std::invalid_argument("RSA extension: blows must be in [1, 100]");
  if (stateModel.meshPoints() != base.meshPoints())
    throw std::invalid_argument("RSA extension: the state model must have the base model's mesh");
}

Eigen::VectorXd RsaExtension::lockedIn(const SoilParameters& soil) const {
  RsaOptions o;
  o.maxBlows = m_blows;
  o.tolerance = 1e-9;  // never met: exactly m_blows blows
  return residualState(m_state, soil, m_effects, o, m_start).meshForce_N;
}

Eigen::VectorXd RsaExtension::simulateForce(const SoilParameters& soil,
                                            const Eigen::Ref<const Eigen::VectorXd>& /*x*/) const {
  const Eigen::VectorXd locked = lockedIn(soil);
  return m_base.simulateForce(m_effects.soilModel(m_base.pileMeshParameters(soil), m_base.pile(), locked));
}

SolverResult RsaExtension::simulate(const SoilParameters& soil, const Eigen::Ref<const Eigen::VectorXd>& /*x*/) const {
  const Eigen::VectorXd locked = lockedIn(soil);
  return m_base.simulate(m_effects.soilModel(m_base.pileMeshParameters(soil), m_base.pile(), locked));
}

MatchQuality RsaExtension::quality(const SolverResult& result, const Eigen::Ref<const Eigen::VectorXd>& /*x*/) const {
  return m_base.quality(result);
}

}  // namespace dm

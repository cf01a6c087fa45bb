#pragma once
//! \file RsaExtension.h
//! The forward model of RSA for the optimizer: every trial soil starts from its own residual state.

#include "diagnose/ModelEffects.h"
#include "match/ForwardModel.h"
#include "match/ModelExtension.h"

namespace dm {

//! ModelExtension without unknowns: for each trial soil, the residual state of that soil (residualState with
//! \p blows blows from \p start, a fixed count so that the misfit is a smooth function of the soil for the
//! optimizer's difference quotients), then the blow from it. Thread-safe (nothing is changed).
class RsaExtension final : public ModelExtension {
 public:
  //! \p base: the forward model without locked-in forces; \p stateModel: the same mesh, for the repeated blows
  //! (a longer analysis, so that the pile is nearer rest when the rest state is taken). Both must outlive this.
  RsaExtension(const ForwardModel& base, const ForwardModel& stateModel, ModelEffects effects, Eigen::VectorXd start,
               int blows);
  [[nodiscard]] int size() const override { return 0; }
  [[nodiscard]] Eigen::VectorXd lower() const override { return {}; }
  [[nodiscard]] Eigen::VectorXd upper() const override { return {}; }
  [[nodiscard]] Eigen::VectorXd simulateForce(const SoilParameters& soil,
                                              const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] SolverResult simulate(const SoilParameters& soil,
                                      const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] MatchQuality quality(const SolverResult& result,
                                     const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  //! The locked-in mesh forces the blow of \p soil starts from.
  [[nodiscard]] Eigen::VectorXd lockedIn(const SoilParameters& soil) const;

 private:
  const ForwardModel& m_base;
  const ForwardModel& m_state;
  ModelEffects m_effects;
  Eigen::VectorXd m_start;
  int m_blows = 1;
};

}  // namespace dm

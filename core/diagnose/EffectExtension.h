#pragma once
//! \file EffectExtension.h
//! The forward model with model effects whose parameters the optimizer fits with the soil.

#include <vector>

#include "diagnose/ModelEffects.h"
#include "match/ForwardModel.h"
#include "match/ModelExtension.h"

namespace dm {

//! ModelExtension over the effects \p kinds: x holds their parameters divided by EffectParameter::scale,
//! in catalogue parameter order, effect after effect.
class EffectExtension final : public ModelExtension {
 public:
  //! \p base is the forward model of the nominal pile; it must outlive this object. \p fixed effects are
  //! in the model with their values held (before the fitted ones).
  EffectExtension(const ForwardModel& base, std::vector<EffectKind> kinds, ModelEffects fixed = {});
  [[nodiscard]] int size() const override { return static_cast<int>(m_lower.size()); }
  [[nodiscard]] Eigen::VectorXd lower() const override { return m_lower; }
  [[nodiscard]] Eigen::VectorXd upper() const override { return m_upper; }
  [[nodiscard]] Eigen::VectorXd simulateForce(const SoilParameters& soil,
                                              const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] SolverResult simulate(const SoilParameters& soil,
                                      const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] MatchQuality quality(const SolverResult& result,
                                     const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  //! The effects for unknowns \p x (values clamped to the bounds), after the fixed ones.
  [[nodiscard]] ModelEffects effects(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  //! Unknowns for \p effects (the free ones: the kinds must match, in order).
  [[nodiscard]] Eigen::VectorXd unknowns(const ModelEffects& effects) const;
  [[nodiscard]] const std::vector<EffectKind>& kinds() const { return m_kinds; }
  //! Computed force of \p soil with \p effects on the base model's time grid.
  static Eigen::VectorXd simulateForce(const ForwardModel& base, const SoilParameters& soil,
                                       const ModelEffects& effects);
  //! The analysis with histories.
  static SolverResult simulate(const ForwardModel& base, const SoilParameters& soil, const ModelEffects& effects);

 private:
  const ForwardModel& m_base;
  std::vector<EffectKind> m_kinds;
  ModelEffects m_fixed;
  Eigen::VectorXd m_lower, m_upper, m_scale;
};

}  // namespace dm

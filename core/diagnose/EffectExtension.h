#pragma once
//! \file EffectExtension.h
//! The forward model with model effects whose parameters the optimizer fits with the soil.

#include <vector>

#include "diagnose/ModelEffects.h"
#include "match/ForwardModel.h"
#include "match/ModelExtension.h"

namespace dm {

//! ModelExtension over the effects \p kinds: x holds their parameters divided by EffectParameter::scale,
//! in catalogue parameter order, effect after effect, then (with a zero-line bound) the nuisance: an
//! accelerometer zero-line offset in units of its bound.
class EffectExtension final : public ModelExtension {
 public:
  //! \p base is the forward model of the nominal pile; it must outlive this object. \p fixed effects are
  //! in the model with their values held (before the fitted ones). \p zeroLineBound_mps2 > 0 adds the
  //! zero-line offset of the measured acceleration, within +- that bound, as one more unknown.
  EffectExtension(const ForwardModel& base, std::vector<EffectKind> kinds, ModelEffects fixed = {},
                  double zeroLineBound_mps2 = 0.0);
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
  //! The zero-line offset for unknowns \p x, m/s^2 (0 without the nuisance).
  [[nodiscard]] double zeroLine(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  //! Unknowns for \p effects (the free ones: the kinds must match, in order) and the offset \p zeroLine_mps2.
  [[nodiscard]] Eigen::VectorXd unknowns(const ModelEffects& effects, double zeroLine_mps2 = 0.0) const;
  [[nodiscard]] const std::vector<EffectKind>& kinds() const { return m_kinds; }
  //! Computed force of \p soil with \p effects on the base model's time grid, the measured acceleration
  //! plus \p zeroLine_mps2 driving the pile.
  static Eigen::VectorXd simulateForce(const ForwardModel& base, const SoilParameters& soil,
                                       const ModelEffects& effects, double zeroLine_mps2 = 0.0);
  //! The analysis with histories.
  static SolverResult simulate(const ForwardModel& base, const SoilParameters& soil, const ModelEffects& effects,
                               double zeroLine_mps2 = 0.0);

 private:
  const ForwardModel& m_base;
  std::vector<EffectKind> m_kinds;
  ModelEffects m_fixed;
  Eigen::VectorXd m_lower, m_upper, m_scale;
  double m_zeroLineBound = 0.0;  // m/s^2; 0: no zero-line unknown
};

}  // namespace dm

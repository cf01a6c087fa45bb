#pragma once
//! \file InspectionModel.h
//! The compute side of "fit by inspection" (Ch. III, data set 12): one blow's forward model and a current
//! trial soil that the engineer edits element by element. Every change re-runs the lumped-mass analysis
//! and refreshes the computed top force, the match quality (A3.74) and the capacity R_o = S_o + S_p (A3.7).
//! Model effects (issue 6 §1, core/diagnose) can be added by hand; they take part in every re-run.

#include <Eigen/Core>

#include "diagnose/ModelEffects.h"
#include "match/ForwardModel.h"
#include "match/MatchQuality.h"
#include "record/BlowSignals.h"
#include "soil/SoilModel.h"
#include "solver/SolverResult.h"

namespace dm {

//! Options of an InspectionModel. validate() throws std::invalid_argument.
struct InspectionModelParams {
  //! The forward model. Its defaults are those of matching, so an edited solution is analysed exactly as
  //! the automatic one was and both capacities and qualities compare (Table 3.3).
  ForwardModelParams forward;
  void validate() const;
};

//! One blow, a current SoilParameters (n soil elements, SI, S_p excluded) and S_p, with the results of the
//! last analysis. Not thread-safe; a re-run reuses the solver's history buffers.
class InspectionModel {
 public:
  //! Builds the forward model of \p blow and analyses \p soil. Throws std::invalid_argument when the blow
  //! cannot be matched, \p soil is invalid or its size is not params.forward.elements, or S_p < 0.
  InspectionModel(const BlowSignals& blow, const SoilParameters& soil, double precompression_N,
                  InspectionModelParams params = {});

  //! Replaces the soil and re-runs the analysis. Throws std::invalid_argument (model unchanged) when
  //! \p soil is invalid or has the wrong size.
  void setSoil(const SoilParameters& soil);
  //! Replaces the model effects (none: the thesis's model) and re-runs the analysis. Throws
  //! std::invalid_argument (model unchanged) when an effect has the wrong parameter count or a value
  //! outside its bounds for this pile (ModelEffect::validate).
  void setEffects(const ModelEffects& effects);
  //! Sets S_p (>= 0); only R_o depends on it, so there is no re-run.
  void setPrecompression(double precompression_N);

  [[nodiscard]] const ForwardModel& forward() const { return m_forward; }
  [[nodiscard]] int elements() const { return m_forward.elements(); }  //!< n
  [[nodiscard]] const SoilParameters& soil() const { return m_soil; }
  //! The effects every re-run applies (empty: the plain model).
  [[nodiscard]] const ModelEffects& effects() const { return m_effects; }
  //! Pile length L below the gauges, m (the scale of the depth bounds of impedance_change).
  [[nodiscard]] double pileLength() const { return m_forward.blow().pile.length(); }
  [[nodiscard]] double precompression() const { return m_precompression; }           //!< S_p, N
  [[nodiscard]] double shearTotal() const { return m_soil.totalUltimate(); }         //!< S_o, N
  [[nodiscard]] double capacity() const { return shearTotal() + m_precompression; }  //!< R_o = S_o + S_p (A3.7)
  //! Depth below the gauges of the lower end of element \p e (ForwardModel::elementDepth).
  [[nodiscard]] double elementDepth(int e) const { return m_forward.elementDepth(e); }
  //! The matching-window time grid (t = 0 at impact) of time(), measuredForce() and computedForce().
  [[nodiscard]] const Eigen::VectorXd& time() const { return m_forward.time(); }
  [[nodiscard]] const Eigen::VectorXd& measuredForce() const { return m_forward.measuredForce(); }
  //! Computed top force, N; with signal_lag it is the force at t - tau, as the measured one lags.
  [[nodiscard]] const Eigen::VectorXd& computedForce() const { return m_computed; }
  [[nodiscard]] const MatchQuality& quality() const { return m_quality; }  //!< MQ, E1-E3, CR1-CR3
  [[nodiscard]] const MatchWindows& windows() const { return m_windows; }  //!< with t_f of (A3.75)
  //! Per soil element: max over time of |D_i(t)| = |d_i v_i| summed over the element's pile masses, N.
  [[nodiscard]] const Eigen::VectorXd& maxDamping() const { return m_maxDamping; }
  //! The last analysis (pile-mesh histories).
  [[nodiscard]] const SolverResult& result() const { return m_result; }

 private:
  void rerun();

  ForwardModel m_forward;
  SoilParameters m_soil;
  ModelEffects m_effects;
  double m_precompression = 0.0;
  SolverResult m_result;
  Eigen::VectorXd m_computed;
  Eigen::VectorXd m_maxDamping;
  MatchQuality m_quality;
  MatchWindows m_windows;
};

}  // namespace dm

#pragma once
//! \file ModelExtension.h
//! Extra unknowns the optimizer fits together with the soil: the model effects of the discrepancy
//! workflow (core/diagnose) plug in here, so that one Levenberg-Marquardt serves both.

#include <Eigen/Core>

#include "match/MatchQuality.h"
#include "soil/SoilModel.h"
#include "solver/SolverResult.h"

namespace dm {

//! The forward model with extra unknowns x (in the optimizer's dimensionless units). All methods are
//! called from several threads at once and must not change the object.
class ModelExtension {
 public:
  virtual ~ModelExtension() = default;
  [[nodiscard]] virtual int size() const = 0;
  [[nodiscard]] virtual Eigen::VectorXd lower() const = 0;  //!< bounds of x
  [[nodiscard]] virtual Eigen::VectorXd upper() const = 0;
  //! Computed top force on ForwardModel::time() for \p soil (n soil elements) and \p x.
  [[nodiscard]] virtual Eigen::VectorXd simulateForce(const SoilParameters& soil,
                                                      const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  //! The analysis with histories (for the final quality and damping).
  [[nodiscard]] virtual SolverResult simulate(const SoilParameters& soil,
                                              const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  //! Match quality of \p result with the extension's comparison (e.g. a signal lag).
  [[nodiscard]] virtual MatchQuality quality(const SolverResult& result,
                                             const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
};

}  // namespace dm

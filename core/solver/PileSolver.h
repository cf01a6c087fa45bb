#pragma once
//! \file PileSolver.h
//! What the forward model needs of a pile model: one blow under a prescribed top history, with the soil
//! laws at the mesh points, returning full histories. Implemented by the lumped-mass model (App. A1) and
//! the dispersion-free characteristics model.

#include <Eigen/Core>

#include "common/Progress.h"
#include "soil/SoilModel.h"
#include "solver/SolverParams.h"
#include "solver/SolverResult.h"

namespace dm {

//! Which pile model integrates the blow.
enum class PileModelKind {
  Lumped,          //!< spring-mass chain, Newmark beta = 1/6 (App. A1); the thesis's model
  Characteristics  //!< method of characteristics on cells of equal travel time (no numerical dispersion)
};
const char* toString(PileModelKind kind);
//! "lumped" or "characteristics"; throws std::invalid_argument naming the accepted values.
PileModelKind parsePileModelKind(const std::string& name);

class PileSolver {
 public:
  virtual ~PileSolver() = default;
  //! t = 0 at impact; \p input is the top acceleration (TopBoundary::Velocity) or force (TopBoundary::Force),
  //! resampled as straight lines and zero before t = 0; \p soil has one law per mesh point or none.
  //! Reuses the storage of \p result.
  virtual void run(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input,
                   const SoilModel& soil, SolverResult& result, const Progress* progress = nullptr) const = 0;
  [[nodiscard]] SolverResult run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                 const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                 const Progress* progress = nullptr) const {
    SolverResult r;
    run(t, input, soil, r, progress);
    return r;
  }
  [[nodiscard]] virtual double timeStep() const = 0;
  [[nodiscard]] virtual const SolverParams& params() const = 0;
  [[nodiscard]] virtual PileModelKind kind() const = 0;
};

}  // namespace dm

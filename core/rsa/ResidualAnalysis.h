#pragma once
//! \file ResidualAnalysis.h
//! Residual stress analysis (RSA): the state a pile comes to rest in after repeated blows, found by repeating
//! "blow from the state -> rest state" until the residual forces stop changing.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/Progress.h"
#include "diagnose/ModelEffects.h"
#include "match/ForwardModel.h"
#include "rsa/RestStateSolver.h"
#include "soil/SoilModel.h"

namespace dm {

//! Options of residualState(). validate() throws std::invalid_argument.
struct RsaOptions {
  //! Converged when no mesh point's residual force changes by more than tolerance x R_o (the capacity of the
  //! trial soil) from one blow to the next.
  double tolerance = 0.005;
  int maxBlows = 10;  //!< blows repeated at most
  RestStateOptions rest;
  void validate() const;
};

enum class RsaTermination {
  Converged,       //!< the residual forces changed by less than the tolerance
  BlowLimit,       //!< maxBlows blows without meeting it
  NoRestState,     //!< the pile found no static equilibrium after a blow (RestStateTermination)
  AnalysisFailed,  //!< the dynamic analysis failed (SolverStatus)
  Cancelled,
};
const char* toString(RsaTermination t);

//! The residual state of one soil model. Forces are positive upwards on the pile (resisting downward
//! motion): the skin holds the pile down against the toe (skin < 0, toe > 0). The skin and toe forces sum
//! to zero at rest (no head force).
struct RsaResult {
  RsaTermination termination = RsaTermination::BlowLimit;
  std::string message;              //!< the criterion and the numbers
  int blows = 0;                    //!< blows analysed
  std::vector<double> maxChange_N;  //!< largest change of a mesh point's residual force, per blow
  Eigen::VectorXd meshForce_N;      //!< residual soil force per mesh point (the locked-in forces of the next blow)
  Eigen::VectorXd pileForce_N;      //!< residual pile force between mesh points, compression positive
  Eigen::VectorXd elementForce_N;   //!< per soil element (ElementMap::gather); the toe element last
  double toeForce_N = 0.0;          //!< residual toe force (the toe mesh point)
  double skinForce_N = 0.0;         //!< sum of the skin residual forces
  double capacity_N = 0.0;          //!< R_o of the soil model (the tolerance's reference)
  double tolerance_N = 0.0;
  [[nodiscard]] bool converged() const { return termination == RsaTermination::Converged; }
};

//! The residual state of \p soil (n soil elements) with \p effects (their soil part) on \p model: the measured
//! blow repeated from the rest state of the blow before, from \p start (mesh-point forces; empty: a pile
//! without residual forces), until the criterion of RsaOptions. Each rest state: RestStateSolver on the mesh
//! chain with every law's committed state, then the locked-in forces plus the change. \p model must hold no
//! locked-in forces itself. Throws std::invalid_argument for bad arguments and for a pile cracked in tension
//! (PileCrackZone: the rest state's chain is linear).
[[nodiscard]] RsaResult residualState(const ForwardModel& model, const SoilParameters& soil,
                                      const ModelEffects& effects, const RsaOptions& options = {},
                                      const Eigen::VectorXd& start = {}, const Progress* progress = nullptr);

//! Replays the committed history of \p soil (reset first) along the mesh histories of \p result, as the
//! solver committed it: the soil's state at the end of the run (the solvers work on their own copy).
void replayCommits(SoilModel& soil, const SolverResult& result);

//! The rest state of \p soil (committed, e.g. by replayCommits) on the chain \p pile from \p start.
[[nodiscard]] RestState restStateOf(const SoilModel& soil, const LumpedPile& pile, const Eigen::VectorXd& start,
                                    double t_s, const RestStateOptions& options = {});

}  // namespace dm

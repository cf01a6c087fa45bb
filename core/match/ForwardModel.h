#pragma once
//! \file ForwardModel.h
//! The forward problem of signal matching: the measured top motion drives the pile model (the
//! characteristics model by default, or the lumped-mass model of App. A1) with a trial soil; the computed top force is
//! compared with the measured one (Ch. II.5, App. A3.6). The analysis starts a little before the detected impact
//! (preImpact_s), so that a late impact pick does not cut off the first part of the motion: the pile is at rest there.

#include <Eigen/Core>

#include <memory>

#include "match/ElementMap.h"
#include "match/MatchQuality.h"
#include "match/MatchWindows.h"
#include "pile/LumpedPile.h"
#include "record/BlowSignals.h"
#include "soil/SoilModel.h"
#include "solver/PileSolver.h"

namespace dm {

struct ForwardModelParams {
  int elements = 10;            //!< n, as in the thesis
  double phi = 2.0;             //!< (A1.13)
  double epsilon = 1e-3;        //!< (A1.11)
  double preImpact_s = 1.0e-3;  //!< start of the analysis before impact (clamped to the record start)
  //! Pile masses per soil element. The n soil elements are the unknowns of matching (as in the thesis);
  //! the pile itself is integrated on a finer mesh so that the lumped model does not smear the hammer
  //! pulse (N = 10 lumped masses filter out everything above c/(pi dL), see the free-pile study).
  //! 0 picks the smallest subdivision with at least minPileMasses masses.
  int subdivisions = 0;
  int minPileMasses = 40;
  //! The pile model. Characteristics (default): no numerical dispersion, so the resistance is not moved
  //! between shaft and toe by the mesh; Lumped: App. A1 on elements x subdivisions masses. A pile with a zone
  //! cracked in tension (PileCrackZone) is always lumped: ForwardModel::pileModel() then says Lumped.
  PileModelKind pileModel = PileModelKind::Characteristics;
  //! Characteristics cell travel time, s; 0 takes it from the record (characteristicsCellTime()).
  double cellTime_s = 0.0;
  //! Characteristics only: segment boundaries at their exact travel time, a cell across one blended
  //! (CharacteristicsMesh::buildBlended), so that the model moves smoothly with a boundary's depth. Set
  //! for the doctor's impedance_change, whose depth x is fitted: on build()'s grid the fit cannot move
  //! x within a cell (a zero difference quotient).
  bool blendSegmentBoundaries = false;
  //! End of the matching window in L/c after t_m. The thesis stops at 4L/c (A3.75); matching the
  //! unloading that follows separates toe from skin resistance (the toe carries no tension, C.5).
  double windowEnd_Lc = 4.0;
  //! Depth below the gauges where the soil starts (from the embedment: L - embedded length), m. < 0: not
  //! given, today's rule (skin elements [e L/n, (e+1) L/n], the top element without soil, A3.6). Given, the
  //! soil elements act over the embedded part of their ranges only (ElementMap::byDepth), the lumped model
  //! included, and the top element carries soil where the embedment reaches into it.
  double soilTop_m = -1.0;
  //! Residual forces locked into the soil at the start of the blow, one per mesh point (positive upwards;
  //! empty: none): the blow starts from that rest state (RSA, ResidualAnalysis). The pile starts unstrained
  //! and the laws report the change from their locked-in force (ResistanceLaw::lockedInForce), which for a
  //! linear pile in equilibrium with those forces is the blow from the rest state; the gauges read the change.
  Eigen::VectorXd lockedIn_N;
  void validate() const;  //!< throws std::invalid_argument
};

//! The characteristics cell travel time that the record asks for: at most two sampling intervals (the
//! solver integrates the straight-line acceleration exactly, so longer cells do not alias the input) and
//! t_m / 8 (the rise to the peak velocity spans 8 cells or more), and at least kMinCellsPerTravelTime cells
//! over L/c. Halving it changes the top force by less than 0.1 % of its peak on the bundled records
//! (CharacteristicsSolver.HalvingTheCellsChangesTheRecordMatchByLessThanOnePercent).
//! The 96 cells are set by the soil, not the waves: the soil acts at the nodes, so a soil element of
//! L/10 holds only 2-3 nodes at 24 cells, and the toe/shaft split of a match still moved with the grid there
//! (recovery study, data/recovery: mean toe error +5.2 % at 24 cells, +1.4 % at 48, +5.3 % at 64, +3.5 % at
//! 96 and at 128 cells over L/c; the median |toe error| 6.7, 4.2, 4.5, 2.9, 3.3 %): from 96 cells on the
//! study's summary no longer moves with the grid. The number was chosen on that study (the only set with a
//! known distribution). Where it binds it costs 4x the cells and 4x the steps of 24 cells; with the solver's
//! vectorized skin loop BM_AutoMatch/10 is still faster than at 34d4395 (README, "Pile models").
inline constexpr double kMinCellsPerTravelTime = 96.0;
//! \p minCells: the cells over L/c at least (matching's kMinCellsPerTravelTime unless a caller states why).
double characteristicsCellTime(const BlowSignals& blow, double minCells = kMinCellsPerTravelTime);

struct Solution;
//! The forward model that re-analyses \p solution as it was found: its element count, pile model and soil
//! top (an embedment), the other settings at matching's defaults. The one place of that rule (editor,
//! solutions list, report, CLI).
ForwardModelParams forwardParamsOf(const Solution& solution);

class ForwardModel {
 public:
  //! Throws std::invalid_argument if the blow is too short (it must reach t_m + 2L/c) or invalid.
  explicit ForwardModel(const BlowSignals& blow, ForwardModelParams params = {});

  [[nodiscard]] const BlowSignals& blow() const { return m_blow; }
  //! The pile mesh: the lumped masses, or the characteristics nodes as an equivalent spring chain (for
  //! the static analysis and depth lookups; CharacteristicsMesh::asLumpedPile).
  [[nodiscard]] const LumpedPile& pile() const { return m_pile; }
  [[nodiscard]] int elements() const { return m_params.elements; }  //!< soil elements n
  //! Lumped pile masses per soil element (0 for the characteristics model, whose nodes are meshPoints()).
  [[nodiscard]] int subdivisions() const { return m_sub; }
  [[nodiscard]] int meshPoints() const { return m_pile.size(); }
  [[nodiscard]] PileModelKind pileModel() const { return m_params.pileModel; }
  //! Soil elements on the mesh points: the one place of that rule.
  [[nodiscard]] const ElementMap& elementMap() const { return m_map; }
  //! The first soil element the parameterization may load: 1 without a soil top (A3.6), else the first
  //! element reaching into the soil.
  [[nodiscard]] int firstSoilElement() const { return m_params.soilTop_m < 0.0 ? 1 : m_map.firstSoilElement(); }
  [[nodiscard]] const ForwardModelParams& params() const { return m_params; }
  [[nodiscard]] const PileSolver& solver() const { return *m_solver; }
  //! Windows with t_f at the end of the matching window; see windowsFor() for (A3.75).
  [[nodiscard]] const MatchWindows& windows() const { return m_windows; }
  //! Measured samples in the matching window [0, t_m + 4L/c] (clamped to the record).
  [[nodiscard]] const Eigen::VectorXd& time() const { return m_time; }
  [[nodiscard]] const Eigen::VectorXd& measuredForce() const { return m_force; }
  [[nodiscard]] const Eigen::VectorXd& measuredVelocity() const { return m_velocity; }
  [[nodiscard]] double maxMeasuredForce() const { return m_maxForce; }
  //! The analysis (solver time 0) starts at this blow time (<= 0): solver time = blow time - start.
  [[nodiscard]] double analysisStart() const { return m_start; }
  //! Pile mass whose history represents soil element \p e (the middle one of its masses; the toe's last).
  [[nodiscard]] int representativeMass(int e) const;
  //! History of pile mass \p mass (row of u, v, a, soil matrices of \p result) at blow time \p t.
  [[nodiscard]] double historyAt(const Eigen::MatrixXd& rows, int mass, double t, double dt) const;

  //! The pile-mesh soil model for n-element soil parameters (ElementMap::spread): each skin element's S0
  //! and d are spread over its mesh points (same quake); the toe element's resistance acts on the toe, and
  //! the lowest skin element extends over the rest of the toe element. With ForwardModelParams::lockedIn_N
  //! the laws are ExtendedSoilLaw holding those forces.
  [[nodiscard]] SoilModel soilModel(const SoilParameters& soil) const;
  //! The same mapping as parameters on the pile mesh (for static analysis and along-pile output).
  [[nodiscard]] SoilParameters pileMeshParameters(const SoilParameters& soil) const;
  //! Depth below the gauges of the lower end of soil element \p e (the toe element ends at L).
  [[nodiscard]] double elementDepth(int e) const;
  //! Histories are on the pile mesh (elements() * subdivisions() masses).
  [[nodiscard]] SolverResult simulate(const SoilModel& soil, const Progress* progress = nullptr) const;
  //! Top force only, on time(): the fast path for optimizers (no element histories are stored).
  [[nodiscard]] Eigen::VectorXd simulateForce(const SoilModel& soil) const { return simulateForce(soil, 0.0); }
  //! As above, for a measured force that lags the true force by \p lag_s: the computed force at t - lag.
  [[nodiscard]] Eigen::VectorXd simulateForce(const SoilModel& soil, double lag_s) const;
  //! As above, driven by the measured acceleration plus \p accelerationOffset_mps2: a zero-line error of the
  //! accelerometers, which integrates into a velocity drift (the doctor's nuisance, Diagnoser).
  [[nodiscard]] Eigen::VectorXd simulateForce(const SoilModel& soil, double lag_s,
                                              double accelerationOffset_mps2) const;
  //! simulate() driven by the measured acceleration plus \p accelerationOffset_mps2.
  [[nodiscard]] SolverResult simulate(const SoilModel& soil, double accelerationOffset_mps2) const;
  void simulate(const SoilModel& soil, SolverResult& reuse) const;
  //! Solver runs (simulate and simulateForce) of all forward models of the process so far: a diagnostic,
  //! for tests that check a caller does not run the solver more often than it needs.
  [[nodiscard]] static long solverRuns();
  //! Computed top force interpolated to time().
  [[nodiscard]] Eigen::VectorXd computedForce(const SolverResult& result) const { return computedForce(result, 0.0); }
  //! Computed top force at time() - \p lag_s (signal_lag: the measured force lags by lag_s).
  [[nodiscard]] Eigen::VectorXd computedForce(const SolverResult& result, double lag_s) const;
  //! Windows with t_f = min(t_m + 4L/c, t_{n,0} + L/c), t_{n,0} the toe's zero velocity (A3.75).
  [[nodiscard]] MatchWindows windowsFor(const SolverResult& result) const;
  //! MatchQuality of a simulation, with the (A3.75) windows.
  [[nodiscard]] MatchQuality quality(const SolverResult& result) const { return quality(result, 0.0); }
  //! MatchQuality with the computed force taken at t - \p lag_s.
  [[nodiscard]] MatchQuality quality(const SolverResult& result, double lag_s) const;

 private:
  BlowSignals m_blow;
  ForwardModelParams m_params;
  int m_sub = 1;
  LumpedPile m_pile;
  std::shared_ptr<const PileSolver> m_solver;           // with histories
  std::shared_ptr<const PileSolver> m_forceOnlySolver;  // top force only (the optimizer's fast path)
  ElementMap m_map;
  MatchWindows m_windows;
  Eigen::VectorXd m_time, m_force, m_velocity;
  double m_start = 0.0;         //!< the analysis starts this long before impact (t < 0)
  Eigen::VectorXd m_inputTime;  //!< blow time shifted so that the analysis starts at 0
  double m_maxForce = 0.0;
};

}  // namespace dm

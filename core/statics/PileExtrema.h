#pragma once
//! \file PileExtrema.h
//! Extrema along the pile over a whole blow: forces, stresses, velocity, displacement and transferred
//! energy per section, and where and when each global maximum occurs (the driving-stress check, Ch. III.4).

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "pile/LumpedPile.h"
#include "pile/PileModel.h"
#include "solver/SolverResult.h"

namespace dm {

//! Per-section maxima of one analysis (either pile model: both return per-mesh histories).
//!
//! Sections, top to toe: the gauges (depth 0: the top force and mesh point 0), the middle of each spring
//! or cell between mesh points i and i+1 (depth LumpedPile::depth_m(i): SolverResult::springForce row i,
//! velocity and displacement the mean of the two points), and the toe (depth L: the toe soil reaction
//! S + D, which is the pile force there, and the toe point). Forces compression positive; velocity and
//! displacement downward positive; the maxima are max_t of the signed value (tension: max_t of -F), 0
//! with time 0 where a section is never in that state. Energy transferred past a section,
//! E(x, t) = int_0^t F(x, s) v(x, s) ds (trapezoidal on the solver grid), its maximum over t (Ch. IV.1);
//! at the gauges this is the transferred energy of the record. Stress = force / A of the segment at the
//! section's depth. Times are blow times (t = 0 at impact): solver time + timeOffset_s.
class PileExtrema {
 public:
  //! Where and when a global maximum occurs.
  struct Peak {
    double value = 0.0;
    double depth_m = 0.0;
    double time_s = 0.0;
  };

  PileExtrema() = default;
  //! \p mesh is the pile mesh the solver ran on (the characteristics nodes as CharacteristicsMesh::asLumpedPile);
  //! \p pile gives the area per depth. Throws std::invalid_argument if \p result has no steps or histories,
  //! or its sizes disagree with \p mesh.
  PileExtrema(const SolverResult& result, const LumpedPile& mesh, const PileModel& pile, double timeOffset_s = 0.0);

  [[nodiscard]] bool empty() const { return m_depth.size() == 0; }
  [[nodiscard]] int size() const { return static_cast<int>(m_depth.size()); }  //!< sections: mesh points + 1
  [[nodiscard]] const Eigen::VectorXd& depth() const { return m_depth; }       //!< below the gauges, m
  [[nodiscard]] const Eigen::VectorXd& area() const { return m_area; }         //!< m^2
  [[nodiscard]] const Eigen::VectorXd& maxCompression() const { return m_value[Compression]; }         //!< N, >= 0
  [[nodiscard]] const Eigen::VectorXd& maxTension() const { return m_value[Tension]; }                 //!< N, >= 0
  [[nodiscard]] Eigen::VectorXd maxCompressionStress() const;                                          //!< Pa, >= 0
  [[nodiscard]] Eigen::VectorXd maxTensionStress() const;                                              //!< Pa, >= 0
  [[nodiscard]] const Eigen::VectorXd& maxVelocity() const { return m_value[Velocity]; }               //!< m/s
  [[nodiscard]] const Eigen::VectorXd& maxDisplacement() const { return m_value[Displacement]; }       //!< m
  [[nodiscard]] const Eigen::VectorXd& maxEnergy() const { return m_value[Energy]; }                   //!< J
  [[nodiscard]] const Eigen::VectorXd& timeOfMaxCompression() const { return m_time[Compression]; }    //!< s
  [[nodiscard]] const Eigen::VectorXd& timeOfMaxTension() const { return m_time[Tension]; }            //!< s
  [[nodiscard]] const Eigen::VectorXd& timeOfMaxVelocity() const { return m_time[Velocity]; }          //!< s
  [[nodiscard]] const Eigen::VectorXd& timeOfMaxDisplacement() const { return m_time[Displacement]; }  //!< s
  [[nodiscard]] const Eigen::VectorXd& timeOfMaxEnergy() const { return m_time[Energy]; }              //!< s

  //! The global maxima over all sections.
  [[nodiscard]] Peak peakCompression() const { return peak(Compression, false); }
  [[nodiscard]] Peak peakTension() const { return peak(Tension, false); }
  [[nodiscard]] Peak peakCompressionStress() const { return peak(Compression, true); }
  [[nodiscard]] Peak peakTensionStress() const { return peak(Tension, true); }
  [[nodiscard]] Peak peakVelocity() const { return peak(Velocity, false); }
  [[nodiscard]] Peak peakDisplacement() const { return peak(Displacement, false); }
  [[nodiscard]] Peak peakEnergy() const { return peak(Energy, false); }

 private:
  enum Kind : std::size_t { Compression, Tension, Velocity, Displacement, Energy, KindCount };
  [[nodiscard]] Peak peak(Kind kind, bool perArea) const;

  Eigen::VectorXd m_depth, m_area;
  // std::array: a C array member makes clang-tidy flag the implicit copy's '__i0' (bugprone-reserved-identifier).
  std::array<Eigen::VectorXd, KindCount> m_value;
  std::array<Eigen::VectorXd, KindCount> m_time;
};

}  // namespace dm

#pragma once
//! \file SoilParameterization.h
//! The unknowns of automated matching and how they map to per-element soil parameters.

#include <vector>

#include <Eigen/Core>

#include "soil/SoilModel.h"

namespace dm {

//! How quakes are tied.
enum class QuakeTie {
  SkinAndToe,  //!< one skin quake and one toe quake (default)
  Single,      //!< one quake for all elements
  PerElement   //!< a quake per element
};

//! How damping is tied.
enum class DampingTie {
  SkinProportional,  //!< skin d_i = j_s S0_i (one factor) plus a free toe d_n (default)
  SmithJ,            //!< all elements d_i = J S0_i (one factor, toe included)
  PerElement         //!< a damping coefficient per element
};

struct ParameterizationOptions {
  QuakeTie quakes = QuakeTie::SkinAndToe;
  DampingTie damping = DampingTie::SkinProportional;
  double quakeCap_m = 3.048e-3;  //!< 0.12 in, the thesis's upper bound (Ch. II.3, A3.60)
  bool freeQuakes = false;       //!< lift the cap (to 5x) when the user frees the quakes
  double quakeMin_m = 0.1e-3;
  bool topSoil = false;  //!< soil on the top element (A3.6 says none)
  //! >= 0: the first element with soil unknowns (the embedment's; overrides topSoil); < 0: by topSoil.
  int firstSoilElement = -1;
  void validate() const;
};

//! Maps a dimensionless vector theta (what the optimizer moves) to SoilParameters and back.
//! theta = [S0_i / s_S (i = first soil element .. n-1)] [damping unknowns] [quake unknowns / 1 mm], with
//! s_S = force scale / n, toe damping scaled by EA/c and the J factors by EA/c / force scale.
class SoilParameterization {
 public:
  SoilParameterization(int elements, double forceScale_N, double impedance_Nspm, ParameterizationOptions options = {});

  [[nodiscard]] int size() const { return m_size; }
  [[nodiscard]] int elements() const { return m_n; }
  [[nodiscard]] SoilParameters toSoil(const Eigen::Ref<const Eigen::VectorXd>& theta) const;
  //! Best theta for given parameters (tied unknowns take S0-weighted means); clamped to the bounds.
  [[nodiscard]] Eigen::VectorXd fromSoil(const SoilParameters& soil) const;
  [[nodiscard]] const Eigen::VectorXd& lower() const { return m_lower; }
  [[nodiscard]] const Eigen::VectorXd& upper() const { return m_upper; }
  //! Index range of the S0 unknowns in theta and the element of each.
  [[nodiscard]] int shearBegin() const { return 0; }
  [[nodiscard]] int shearCount() const { return m_n - m_first; }
  [[nodiscard]] double shearScale() const { return m_sS; }

 private:
  int m_n;
  int m_first;
  double m_sS;
  double m_z;
  double m_forceScale;
  ParameterizationOptions m_opt;
  int m_dampBegin = 0, m_dampCount = 0, m_quakeBegin = 0, m_quakeCount = 0, m_size = 0;
  Eigen::VectorXd m_lower, m_upper;
};

}  // namespace dm

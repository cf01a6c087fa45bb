#pragma once
//! \file ResultsTable.h
//! The standard results table of a match: per soil element R_u, the force in the pile at R_u, the running
//! sum, unit resistances, Smith damping and quake; totals and averages for shaft and toe.

#include <vector>

#include <Eigen/Core>

#include "soil/SoilModel.h"
#include "statics/ResultsTableParams.h"

namespace dm {

//! Built from the soil of a solution (S_{0,i}, q_i and the damping constants d_i of A3.38, the dynamic
//! resistance: S_p not included, so the sums are the solution's shaft and toe). Elements 0 .. n-2 are skin,
//! n-1 the toe. SI; NaN where a value does not apply (a unit value without a length or perimeter, a Smith
//! factor without R_u).
//!
//! Formulas (i an element, Z = EA/c at the gauges):
//! - force in the pile at R_u, at the element's lower end with every spring at S_0 (the last stage of A2):
//!   F_i = sum_{j>i} R_u,j for a skin element (the toe plus the skin below it), F_toe = R_u,toe;
//! - unit resistance per length R_u,i / (z_bottom - z_top) (skin), per shaft area that / perimeter; the
//!   toe's per area R_u,toe / A_toe;
//! - Smith damping factor J_i = d_i / R_u,i (s/m); shaft J_s = sum_skin d / R_s (the R_u-weighted mean
//!   of the J_i), toe J_t = d_toe / R_b;
//! - equivalent Case damping J_c = sum d / Z (dimensionless; the damping force d v = J_c Z v), for the
//!   shaft, the toe and the whole pile;
//! - shaft quake Q_s = sum_skin R_u q / R_s (R_u-weighted), toe quake Q_t = q_toe.
class ResultsTable {
 public:
  struct Row {
    int index = 0;                  //!< 1-based soil element
    double depthTop_m = 0.0;        //!< top of the element's soil below the gauges
    double depth_m = 0.0;           //!< lower end below the gauges (the toe: L)
    double ultimate_N = 0.0;        //!< R_u = S_0
    double pileForce_N = 0.0;       //!< force in the pile at R_u, at depth_m
    double runningSum_N = 0.0;      //!< sum of R_u from the top to this element
    double perLength_Npm = 0.0;     //!< R_u per length of soil
    double perArea_Pa = 0.0;        //!< R_u per shaft area (the toe: per toe area)
    double smithDamping_spm = 0.0;  //!< J = d / R_u
    double quake_m = 0.0;           //!< q
    double damping_Nspm = 0.0;      //!< d (A3.38)
    bool toe = false;               //!< the toe element (n-1)
  };
  struct Totals {
    double ultimate_N = 0.0;           //!< R_u = R_s + R_b
    double shaft_N = 0.0;              //!< R_s
    double toe_N = 0.0;                //!< R_b
    double smithShaft_spm = 0.0;       //!< J_s
    double smithToe_spm = 0.0;         //!< J_t
    double caseShaft = 0.0;            //!< sum_skin d / Z
    double caseToe = 0.0;              //!< d_toe / Z
    double caseTotal = 0.0;            //!< sum d / Z
    double quakeShaft_m = 0.0;         //!< Q_s
    double quakeToe_m = 0.0;           //!< Q_t
    double maxDisplacement_m = 0.0;    //!< top, final analysis
    double finalDisplacement_m = 0.0;  //!< top, end of the final analysis
  };

  //! \p topDepth_m and \p bottomDepth_m per element (the ElementMap ranges), \p impedance_Nspm the Z of the
  //! record, the top displacements of the final analysis. Throws std::invalid_argument for sizes that
  //! disagree, fewer than 2 elements, invalid soil or params, Z <= 0 or non-finite displacements.
  static ResultsTable build(const SoilParameters& soil, const Eigen::Ref<const Eigen::VectorXd>& topDepth_m,
                            const Eigen::Ref<const Eigen::VectorXd>& bottomDepth_m, double impedance_Nspm,
                            double maxDisplacement_m, double finalDisplacement_m,
                            const ResultsTableParams& params = {});

  [[nodiscard]] const std::vector<Row>& rows() const { return m_rows; }
  [[nodiscard]] const Totals& totals() const { return m_totals; }
  [[nodiscard]] const ResultsTableParams& params() const { return m_params; }
  [[nodiscard]] bool empty() const { return m_rows.empty(); }

 private:
  std::vector<Row> m_rows;
  Totals m_totals;
  ResultsTableParams m_params;
};

}  // namespace dm

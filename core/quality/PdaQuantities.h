#pragma once
//! \file PdaQuantities.h
//! The standard per-blow quantities of dynamic testing practice (PDA output), SI.

#include <optional>

#include <nlohmann/json.hpp>

#include "quality/ChannelSignals.h"
#include "record/BlowSignals.h"
#include "simplified/SimplifiedMethods.h"

namespace dm {

//! What the user gives for the PDA quantities.
struct PdaOptions {
  double caseDamping = kDefaultCaseDamping;  //!< J_c of RSP and RMX, [0, 1.5]
  double rmxWindow_s = 0.030;                //!< window of t_1 for RMX after t_m
  std::optional<double> ratedEnergy_J;       //!< rated hammer energy, for ETR
  void validate() const;                     //!< throws std::invalid_argument
};

//! Per-blow quantities. Forces are TOTAL pile-top forces F + S_p (as the Case Method, SimplifiedMethods.h);
//! t = 0 at impact; displacements relative to impact. Waves: WD = (F + Z v) / 2, WU = (F - Z v) / 2.
struct PdaQuantities {
  double fmx_N = 0.0;         //!< FMX: max force after impact
  double vmx_mps = 0.0;       //!< VMX: max velocity after impact
  double dmx_m = 0.0;         //!< DMX: max displacement after impact
  double dfn_m = 0.0;         //!< DFN: displacement at the record end
  double emx_J = 0.0;         //!< EMX: max over t of the trapezoid integral of F v from impact
  std::optional<double> etr;  //!< ETR = EMX / rated energy
  double csx_Pa = 0.0;        //!< CSX: FMX / A at the gauges
  double csi_Pa = 0.0;        //!< CSI: largest individual strain channel force / A
  //! CSB: max over t of (WD(t) + WU(t + 2L/c)) / A_toe, the toe force at t + L/c of a uniform pile
  //! without shaft resistance (with shaft resistance an upper bound by the mobilized shaft resistance).
  double csb_Pa = 0.0;
  //! TSX: max tension stress along the pile, max over t and 0 <= x <= L of -(WD(t - x/c) + WU(t + x/c)) / A
  //! (uniform pile, soil neglected), 0 when no tension.
  double tsx_Pa = 0.0;
  //! BTA: beta = (1 + r) / (1 - r), r = - (the largest drop of WU, 5-sample average, within one rise time
  //! before 0.97 x 2L/c) / (WD at the first peak - the resistance above the drop, as the rise of WU from
  //! that peak to the drop's start): Rausche and Goble 1979 with their correction for the resistance
  //! above the damage; 1 when no drop exceeds 4 times the pre-impact noise of WU. Exact for an impedance
  //! step without soil; resistance below the step fills part of the drop, so beta then reads high.
  double bta = 1.0;
  std::optional<double> btaDepth_m;  //!< depth of the drop, c (t_drop - t_peak) / 2
  std::optional<double> rsp_N;       //!< Case RSP at t_m with J_c (nullopt when the record is too short)
  std::optional<double> rmx_N;       //!< Case RMX with J_c
  double caseDamping = 0.0;          //!< J_c used

  //! Computes the quantities of \p blow; \p channels (may be null) gives CSI.
  static PdaQuantities compute(const BlowSignals& blow, const ChannelSignals* channels, const PdaOptions& options = {});
  //! {"FMX_N", "VMX_mps", "DMX_m", "DFN_m", "EMX_J", "ETR", "CSX_Pa", "CSI_Pa", "CSB_Pa", "TSX_Pa", "BTA",
  //! "BTA_depth_m", "RSP_N", "RMX_N", "JC"}; unknown values are null.
  [[nodiscard]] nlohmann::json toJson() const;
};

}  // namespace dm

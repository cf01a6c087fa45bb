#pragma once
//! \file SimplifiedMethods.h
//! Simplified static-capacity predictions: Phase I, II, IIA and III (App. D, Ch. I eq. 1.2, Ch. II.6)
//! and the Case Method RSP / RMX.
//!
//! Conventions: t = 0 at impact, compression and downward velocity positive, SI. Phase I, II, IIA and
//! the Case Method use the TOTAL pile-top force F + S_p (BlowSignals::force has S_p removed, App. B), so
//! their results are capacities R_0 and not the dynamically mobilized part only. Phase III works on the
//! Measured Delta curve (dynamic) and adds S_p to its shear at the end, as the App. D example does.
//! Every function throws std::invalid_argument on unusable input (empty or inconsistent signals,
//! non-positive impedance, L/c or pile mass, t_m outside the record, bad parameters).

#include <optional>

#include "delta/DeltaCurves.h"
#include "record/BlowSignals.h"
#include "simplified/CaseRmxResult.h"
#include "simplified/PhaseIIIForces.h"
#include "simplified/PhaseIIIResult.h"
#include "simplified/PhaseResult.h"

namespace dm {

//! Choice of t_1 in Phase IIA (App. D (i)).
enum class PhaseIIAVariant {
  ZeroVelocity,     //!< t_1 = first zero of the top velocity after t_m (the thesis's choice)
  MinimumVelocity,  //!< t_1 = time of the minimum top velocity in [t_m, end - 2L/c], for blows that never reach v = 0
};

//! First time after t_m at which the top velocity reaches zero (linear interpolation between the
//! samples that bracket the sign change); nullopt when it stays positive to the record end.
std::optional<double> firstZeroVelocityTime(const BlowSignals& blow);

//! Phase I (D.1), (1.2): R_0 = F(t_0) - M a(t_0), t_0 = firstZeroVelocityTime(), M = pile mass.
//! Invalid (valid = false) when the velocity does not reach zero after t_m.
PhaseResult phaseI(const BlowSignals& blow);

//! Phase II (D.3): R_0 = F(t_0) - (M / Delta T) int_{t_m}^{t_0} a dt with Delta T = t_0 - t_m.
//! The integral is v(t_0) - v(t_m) (the velocity is the integral of the acceleration).
//! Invalid when the velocity does not reach zero after t_m.
PhaseResult phaseII(const BlowSignals& blow);

//! Phase IIA (D.13): R_0 = (F(t_1) + F(t_2)) / 2 - (M / Delta T) int_{t_1}^{t_2} a dt, t_2 = t_1 + 2L/c,
//! Delta T = 2L/c, the integral taken as v(t_2) - v(t_1). For a uniform pile M / (2L/c) = Z / 2, so this
//! equals the Case Method total resistance RTL at t_1. Invalid when the chosen t_1 does not exist
//! (no zero velocity) or t_2 lies past the record end.
PhaseResult phaseIIA(const BlowSignals& blow, PhaseIIAVariant variant = PhaseIIAVariant::ZeroVelocity);

//! Modified Delta curve (D.16) at time \p tt (meaningful for t_m + 2L/c <= t <= t_m + 4L/c):
//! Delta(t) + Delta(t - 2L/c) - v_A(t - 4L/c) / max v_A * Delta(t_m + 2L/c) / 2, with max v_A = v_A(t_m),
//! Delta and v_A zero before impact and Delta(t_m + 2L/c) from the Measured Delta curve.
double modifiedDelta(const BlowSignals& blow, const MeasuredDelta& delta, double tt);

//! Phase III (App. D (ii)) on the Measured Delta curve \p delta of \p blow (pass a smoothed or
//! start-zeroed curve if wanted, App. A3.7). On the window t_m + 2L/c <= t <= t_m + 4L/c it forms the
//! Modified Delta curve (D.16) and finds its first meeting with (4EA/c) v_A(t - 2L/c) (D.21), at
//! t_{n,0} + L/c (linear interpolation between samples; a curve already at or above the bound at the
//! window start meets it there: refusal, noted). Then S_{n,0} = Delta_mod / 2 there (D.24) and
//! max D = Delta_mod(t_m + 2L/c) / 2 - S_{n,0} (D.25). Without a meeting in the window (low driving
//! resistance) S_{n,0} = (c / 2L) int Delta_mod dt over [t_m + 2.5L/c, t_m + 3.5L/c] (D.26, trapezoid
//! rule on the window samples). capacity_N = S_{n,0} + S_p. Invalid when the record ends before t_m + 4L/c.
PhaseIIIResult phaseIII(const BlowSignals& blow, const MeasuredDelta& delta);

//! (D.24), (D.25) from the two Delta values: S_{n,0} = deltaAtIntersection / 2,
//! max D = deltaAtTmPlus2L / 2 - S_{n,0}.
PhaseIIIForces phaseIIIFromDelta(double deltaAtIntersection_N, double deltaAtTmPlus2L_N);

//! Largest allowed Case damping factor J_c (dimensionless).
inline constexpr double kMaxCaseDamping = 1.5;
//! The default J_c of every surface (match, check, info, the report and the GUI), so that RSP and RMX of
//! one blow read the same everywhere; users set their own (--jc, MatchRequest::caseDamping).
inline constexpr double kDefaultCaseDamping = 0.4;

//! Case Method static resistance RSP at \p t1 (standard Case Method formulation, Goble, Rausche and
//! Likins; not part of the thesis). With total forces F_i = F(t_i) + S_p, v_i = v(t_i), t_2 = t1 + 2L/c:
//!   RTL = [(F_1 + Z v_1) + (F_2 - Z v_2)] / 2,   RSP = RTL - J_c [(F_1 + Z v_1) - RTL].
//! (F_1 + Z v_1) - RTL is Z times the toe velocity at t1 + L/c, so J_c Z is a toe damper; for a pile
//! with toe resistance only, RTL is the toe force at t1 + L/c (plus S_p). Throws if J_c is outside
//! [0, 1.5] or t1 is outside [0, end - 2L/c].
double caseRsp(const BlowSignals& blow, double jc, double t1_s);
//! caseRsp at t1 = t_m.
double caseRsp(const BlowSignals& blow, double jc);

//! Case Method RMX: the maximum of RSP(t_1) over t_1 in [t_m, min(t_m + window_s, end - 2L/c)],
//! sampled at the record's samples in the window and at both window ends. Throws like caseRsp, and
//! if window_s is not positive or the record ends before t_m + 2L/c.
CaseRmxResult caseRmx(const BlowSignals& blow, double jc, double window_s = 0.030);

}  // namespace dm

#pragma once
//! \file ExtendedSoilLaw.h
//! The thesis's soil (A3.30, A3.38) with the model effects of the discrepancy workflow (core/diagnose):
//! unloading quake, hardening, toe gap, damping drop, Smith damping, radiation damping and residual force.

#include <algorithm>

#include "soil/ResistanceLaw.h"

namespace dm {

//! Parameters of ExtendedSoilLaw. With the defaults the law is exactly ElastoPlasticLaw. SI.
struct ExtendedSoilParams {
  double ultimate_N = 0.0;    //!< S_{i,0}
  double quake_m = 0.0;       //!< q_i (> 0 when ultimate > 0)
  double damping_Nspm = 0.0;  //!< d_i (A3.38)
  bool toe = false;           //!< no tension (C.5), damper in compression only
  //! unloading_quake C in (0, 1]: unloading and reloading stiffness S0/(C q) instead of S0/q.
  double unloadingFactor = 1.0;
  //! hardening h >= 0: beyond the quake the static resistance keeps rising with stiffness h S0/q.
  double hardening = 0.0;
  //! toe_gap g >= 0 (toe only): the toe acts on u - g, and only once u > g.
  double gap_m = 0.0;
  //! damping_drop r in [0, 1]: once the local velocity has passed its first maximum, d becomes r d.
  double dampingRatioAfterPeak = 1.0;
  //! smith_damping: D = d (|S(t)| / S0) v, Smith's R_s(1 + J v) with J = d / S0, instead of D = d v.
  bool smith = false;
  //! radiation_damping (skin): a soil mass behind the spring and dashpot, held by a support damper.
  double soilMass_kg = 0.0;
  double supportDamping_Nspm = 0.0;  //!< the support damper (> 0 when soilMass_kg > 0)
  //! residual_force: static force locked in at the start of the blow (toe >= 0, skin may be < 0). The law
  //! reports the change from it: the gauges are zeroed on the locked-in state.
  double initialForce_N = 0.0;
  //! Sets initialForce_N to \p force_N within what the spring can hold, [-S0, S0] on the skin (C.4), [0, S0] at
  //! the toe (C.5): the one rule for locking a residual force into a spring (residual_force, RSA).
  void lockIn(double force_N);
  void validate() const;  //!< throws std::invalid_argument naming the parameter
};

//! Elastic-plastic spring in an offset form: S = k_b (w - w_0) on the current branch, k_b = S0/q on first
//! loading and S0/(C q) once the element has unloaded; yield at Y+ (S0, rising by h S0/q per unit plastic
//! slip), slip at -S0 on the skin (C.4), no tension at the toe (C.5). w = u - g - u_s (gap, soil mass).
class ExtendedSoilLaw final : public ResistanceLaw {
 public:
  explicit ExtendedSoilLaw(const ExtendedSoilParams& params);
  [[nodiscard]] std::unique_ptr<ResistanceLaw> clone() const override;
  void reset() override;
  [[nodiscard]] SoilForce trial(double u, double v, double t) const override;
  void commit(double u, double v, double t) override;
  [[nodiscard]] double dampingTangent(double u, double v) const override;
  [[nodiscard]] double ultimate() const override { return m_params.ultimate_N; }
  [[nodiscard]] double lockedInForce() const override { return m_params.initialForce_N; }
  //! S0/(C q), with hardening h S0/q on first loading if larger.
  [[nodiscard]] double unloadingStiffness() const override {
    return std::max(m_k / m_params.unloadingFactor, m_params.hardening * m_k);
  }
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] const ExtendedSoilParams& params() const { return m_params; }
  //! The static spring at one spring displacement w: the force, the state a commit there leaves, and dS/dw.
  struct Static {
    double force;   //!< absolute static force
    double offset;  //!< w_0 after the step
    double yield;   //!< Y+ after the step
    bool yielding;  //!< on the plastic branch
    bool virgin;    //!< still on first loading after the step
    double slope;   //!< dS/dw on the branch the step is on
  };
  //! The law at one pile displacement u, given the committed history: the spring displacement, whether the
  //! toe is in contact (toe gap) and, if so, the spring there.
  struct Point {
    double w = 0.0;
    bool contact = false;
    Static spring{};
  };
  //! The characteristics node equation impedance v + R(uBase + h v, v) = drive for v, by Newton steps on the
  //! law's own slope from \p guess: R is piecewise linear in v (but for Smith damping), so a step from a
  //! point on the root's piece lands on the root. Converged when |g| <= 1e-12 impedance (|v| + 1e-6), the
  //! accuracy of solveNodeEquation's Residual stop (the slope of g is at least the impedance). NaN when 8
  //! steps do not converge (Newton can cycle at a kink): the caller then brackets the root. \p root, if
  //! given, receives the law's point at u = uBase + h v (for accept()).
  [[nodiscard]] double implicitVelocity(double impedance, double drive, double uBase, double h, double guess,
                                        Point* root = nullptr) const;
  //! trial() and commit() at once, for the solver's end of step: the force at the accepted state. \p known
  //! (optional): a point from implicitVelocity, used when it is at u's spring displacement, which saves
  //! evaluating the spring again; else the law evaluates it. The result is trial()'s and the state commit()'s.
  SoilForce accept(double u, double v, double t, const Point* known = nullptr);
  //! True once the damping has dropped to r d (damping_drop).
  [[nodiscard]] bool dampingDropped() const { return m_dropped; }

 private:
  [[nodiscard]] Static staticAt(double w) const;
  [[nodiscard]] Point pointAt(double u) const;
  [[nodiscard]] SoilForce forceAt(const Point& p, double v) const;
  void commitAt(const Point& p, double v, double t);
  [[nodiscard]] double springDisplacement(double u) const { return u - m_params.gap_m - m_us; }
  [[nodiscard]] double dampingFactor(double staticForce) const;
  [[nodiscard]] bool inContact(double w) const;

  ExtendedSoilParams m_params;
  double m_k = 0.0;        // S0 / q
  double m_offset = 0.0;   // w_0
  double m_yield = 0.0;    // Y+
  bool m_virgin = true;    // first loading (stiffness S0/q)
  double m_wLast = 0.0;    // committed spring displacement
  double m_fLast = 0.0;    // committed static force (absolute)
  bool m_touched = false;  // toe gap closed at least once
  double m_vPeak = 0.0;
  bool m_dropped = false;
  double m_us = 0.0, m_vs = 0.0, m_tLast = 0.0;  // soil mass
  bool m_started = false;
};

}  // namespace dm

#pragma once
//! \file ElastoPlasticLaw.h
//! Elastic-plastic spring with quake plus a linear dashpot: the thesis's soil model.

#include "soil/ResistanceLaw.h"

namespace dm {

//! Parameters of the standard law. validate() throws std::invalid_argument.
struct ElastoPlasticParams {
  double ultimate_N = 0.0;    //!< S_{i,0}
  double quake_m = 0.0;       //!< q_i (> 0 when ultimate > 0)
  double damping_Nspm = 0.0;  //!< d_i (A3.38)
  bool toe = false;           //!< toe: no tension (C.5), damper in compression only
  void validate() const;
};

//! S_i(t) per (A3.30) and (C.2)-(C.4): loading and unloading with the same stiffness S0/q, plastic
//! slip at +S0 and, on the skin, at -S0 (C.4). At the toe the spring carries no tension (C.5): when
//! the pile lifts off, a gap opens and reloading starts when it closes. D_i = d_i v_i (A3.38, C.6),
//! at the toe only while v > 0.
class ElastoPlasticLaw final : public ResistanceLaw {
 public:
  explicit ElastoPlasticLaw(const ElastoPlasticParams& params);
  [[nodiscard]] std::unique_ptr<ResistanceLaw> clone() const override;
  void reset() override;
  // Defined inline below: the solver calls them non-virtually on its hot path.
  [[nodiscard]] SoilForce trial(double u, double v, double t) const override;
  void commit(double u, double v, double t) override;
  [[nodiscard]] double dampingCoefficient() const { return m_params.damping_Nspm; }
  //! dS/du at \p u given the committed history: S0/q on the elastic branch, 0 where the spring yields or
  //! the toe has lifted off (A3.30, C.4, C.5).
  [[nodiscard]] double staticTangent(double u) const {
    if (m_stiffness <= 0.0) return 0.0;
    const double elastic = m_stiffness * (u - m_offset);
    return (elastic < m_params.ultimate_N && elastic > lowerLimit()) ? m_stiffness : 0.0;
  }
  //! trial() and commit() at once, for the solver's end of step: the force at the accepted state.
  SoilForce accept(double u, double v, double t);
  [[nodiscard]] double ultimate() const override { return m_params.ultimate_N; }
  [[nodiscard]] double unloadingStiffness() const override { return m_stiffness; }
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] const ElastoPlasticParams& params() const { return m_params; }
  //! Plastic offset: the displacement at which the spring is unstressed.
  [[nodiscard]] double plasticOffset() const { return m_offset; }
  //! The plastic offset reset() goes back to (set by setInitialForce, else 0).
  [[nodiscard]] double initialOffset() const { return m_initialOffset; }
  //! Spring stiffness S0/q, N/m (0 when S0 = 0).
  [[nodiscard]] double stiffness() const { return m_stiffness; }
  //! Reciprocals of the node equation's slopes for one impedance and half step h (constant over a run).
  struct ImplicitCoefficients {
    double elastic = 0.0, plastic = 0.0;                  //!< 1/(Z + d + k h), 1/(Z + d)
    double elasticNoDamper = 0.0, plasticNoDamper = 0.0;  //!< the same without the damper (toe lifting off)
  };
  [[nodiscard]] ImplicitCoefficients implicitCoefficients(double impedance, double h) const {
    const double d = m_params.damping_Nspm, kh = m_stiffness * h;
    return {1.0 / (impedance + d + kh), 1.0 / (impedance + d), 1.0 / (impedance + kh), 1.0 / impedance};
  }
  //! The v that solves  impedance v + S(uBase + h v) + D(v) = drive  exactly (S and D as in trial(), the
  //! committed history), with \p c from implicitCoefficients(impedance, h): the implicit node equation of
  //! the characteristics solver. The left side increases with v, so the branch (elastic, yield at +S0 or at
  //! the lower limit; toe damper on or off) is the one whose solution lies inside it.
  [[nodiscard]] double implicitVelocity(const ImplicitCoefficients& c, double drive, double uBase, double h) const;
  //! Start the blow with a locked-in static force (residual force); the offset is set so that S(0) = force.
  void setInitialForce(double force_N);

 private:
  [[nodiscard]] double staticForce(double u) const;
  [[nodiscard]] double lowerLimit() const { return m_params.toe ? 0.0 : -m_params.ultimate_N; }  // (C.4), (C.5)

  ElastoPlasticParams m_params;
  double m_stiffness = 0.0;
  double m_offset = 0.0;
  double m_initialOffset = 0.0;
};

inline double ElastoPlasticLaw::staticForce(double u) const {
  if (m_stiffness <= 0.0) return 0.0;
  const double elastic = m_stiffness * (u - m_offset);
  return elastic > m_params.ultimate_N ? m_params.ultimate_N
                                       : (elastic < lowerLimit() ? lowerLimit() : elastic);  // (A3.30)
}

inline SoilForce ElastoPlasticLaw::trial(double u, double v, double /*t*/) const {
  SoilForce f;
  f.staticForce = staticForce(u);
  f.dampingForce = m_params.damping_Nspm * v;  // (A3.38)
  if (m_params.toe && f.dampingForce < 0.0) f.dampingForce = 0.0;
  return f;
}

inline SoilForce ElastoPlasticLaw::accept(double u, double v, double t) {
  const SoilForce f = ElastoPlasticLaw::trial(u, v, t);
  ElastoPlasticLaw::commit(u, v, t);
  return f;
}

inline double ElastoPlasticLaw::implicitVelocity(const ImplicitCoefficients& c, double drive, double uBase,
                                                 double h) const {
  const double k = m_stiffness;
  const auto solve = [&](double invElastic, double invPlastic) {
    if (k <= 0.0) return drive * invPlastic;
    const double v = (drive - k * (uBase - m_offset)) * invElastic;  // elastic branch
    const double elastic = k * (uBase + h * v - m_offset);
    if (elastic > m_params.ultimate_N) return (drive - m_params.ultimate_N) * invPlastic;
    if (elastic < lowerLimit()) return (drive - lowerLimit()) * invPlastic;
    return v;
  };
  const double v = solve(c.elastic, c.plastic);
  if (m_params.toe && v < 0.0) return solve(c.elasticNoDamper, c.plasticNoDamper);  // damper in compression (C.6)
  return v;
}

inline void ElastoPlasticLaw::commit(double u, double /*v*/, double /*t*/) {
  if (m_stiffness <= 0.0) return;
  const double elastic = m_stiffness * (u - m_offset);
  if (elastic > m_params.ultimate_N) {
    m_offset = u - m_params.ultimate_N / m_stiffness;  // plastic set downwards
  } else if (!m_params.toe && elastic < -m_params.ultimate_N) {
    m_offset = u + m_params.ultimate_N / m_stiffness;  // skin slips upwards (C.4)
  }
  // Toe in tension: the gap opens, the soil stays where it was; the offset is kept (C.5).
}

}  // namespace dm

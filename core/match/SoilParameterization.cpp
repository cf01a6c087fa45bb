#include "match/SoilParameterization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dm {

namespace {
constexpr double kQuakeUnit = 1.0e-3;  // theta for quakes is in mm
constexpr double kMaxShearTheta = 60.0;
constexpr double kMaxToeDamping = 4.0;  // d_n / (EA/c)
constexpr double kMaxJTheta = 20.0;
}  // namespace

void ParameterizationOptions::validate() const {
  if (!(quakeCap_m > 0.0) || !(quakeMin_m > 0.0) || quakeMin_m >= quakeCap_m)
    throw std::invalid_argument("quake bounds must satisfy 0 < min < cap");
}

SoilParameterization::SoilParameterization(int elements, double forceScale_N, double impedance_Nspm,
                                           ParameterizationOptions options)
    : m_n(elements),
      m_first(options.firstSoilElement >= 0 ? options.firstSoilElement : (options.topSoil ? 0 : 1)),
      m_z(impedance_Nspm),
      m_forceScale(forceScale_N),
      m_opt(options) {
  m_opt.validate();
  if (elements < 3) throw std::invalid_argument("parameterization needs at least 3 elements");
  if (m_first >= elements - 1) throw std::invalid_argument("parameterization needs a skin element in the soil");
  if (!(forceScale_N > 0.0) || !(impedance_Nspm > 0.0))
    throw std::invalid_argument("parameterization needs positive force scale and impedance");
  m_sS = forceScale_N / elements;
  const int shear = m_n - m_first;
  m_dampBegin = shear;
  switch (m_opt.damping) {
    case DampingTie::SkinProportional:
      m_dampCount = 2;
      break;
    case DampingTie::SmithJ:
      m_dampCount = 1;
      break;
    case DampingTie::PerElement:
      m_dampCount = shear;
      break;
  }
  m_quakeBegin = m_dampBegin + m_dampCount;
  switch (m_opt.quakes) {
    case QuakeTie::SkinAndToe:
      m_quakeCount = 2;
      break;
    case QuakeTie::Single:
      m_quakeCount = 1;
      break;
    case QuakeTie::PerElement:
      m_quakeCount = shear;
      break;
  }
  m_size = m_quakeBegin + m_quakeCount;
  m_lower = Eigen::VectorXd::Zero(m_size);
  m_upper = Eigen::VectorXd::Constant(m_size, kMaxShearTheta);
  for (int k = m_dampBegin; k < m_quakeBegin; ++k) m_upper(k) = kMaxToeDamping;
  if (m_opt.damping != DampingTie::PerElement) m_upper.segment(m_dampBegin, m_dampCount).setConstant(kMaxJTheta);
  if (m_opt.damping == DampingTie::SkinProportional) m_upper(m_dampBegin + 1) = kMaxToeDamping;
  const double cap = m_opt.quakeCap_m * (m_opt.freeQuakes ? 5.0 : 1.0);
  m_lower.segment(m_quakeBegin, m_quakeCount).setConstant(m_opt.quakeMin_m / kQuakeUnit);
  m_upper.segment(m_quakeBegin, m_quakeCount).setConstant(cap / kQuakeUnit);
}

SoilParameters SoilParameterization::toSoil(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  if (theta.size() != m_size) throw std::invalid_argument("parameter vector has the wrong size");
  SoilParameters s = SoilParameters::zeros(m_n);
  const int toe = m_n - 1;
  for (int i = m_first; i < m_n; ++i) s.ultimate_N(i) = std::max(0.0, theta(i - m_first)) * m_sS;
  const double jScale = m_z / m_forceScale;  // J theta -> s/m
  switch (m_opt.damping) {
    case DampingTie::SkinProportional:
      for (int i = m_first; i < toe; ++i) s.damping_Nspm(i) = theta(m_dampBegin) * jScale * s.ultimate_N(i);
      s.damping_Nspm(toe) = theta(m_dampBegin + 1) * m_z;
      break;
    case DampingTie::SmithJ:
      for (int i = m_first; i < m_n; ++i) s.damping_Nspm(i) = theta(m_dampBegin) * jScale * s.ultimate_N(i);
      break;
    case DampingTie::PerElement:
      for (int i = m_first; i < m_n; ++i) s.damping_Nspm(i) = theta(m_dampBegin + i - m_first) * m_z;
      break;
  }
  for (int i = m_first; i < m_n; ++i) {
    double q = 0.0;
    switch (m_opt.quakes) {
      case QuakeTie::SkinAndToe:
        q = theta(m_quakeBegin + (i == toe ? 1 : 0));
        break;
      case QuakeTie::Single:
        q = theta(m_quakeBegin);
        break;
      case QuakeTie::PerElement:
        q = theta(m_quakeBegin + i - m_first);
        break;
    }
    s.quake_m(i) = q * kQuakeUnit;
  }
  return s;
}

Eigen::VectorXd SoilParameterization::fromSoil(const SoilParameters& soil) const {
  if (soil.size() != m_n) throw std::invalid_argument("soil parameters have the wrong number of elements");
  Eigen::VectorXd th = Eigen::VectorXd::Zero(m_size);
  const int toe = m_n - 1;
  for (int i = m_first; i < m_n; ++i) th(i - m_first) = soil.ultimate_N(i) / m_sS;
  const double jScale = m_z / m_forceScale;
  double skinS = 0.0, skinD = 0.0;
  for (int i = m_first; i < toe; ++i) {
    skinS += soil.ultimate_N(i);
    skinD += soil.damping_Nspm(i);
  }
  switch (m_opt.damping) {
    case DampingTie::SkinProportional:
      th(m_dampBegin) = skinS > 0.0 ? skinD / skinS / jScale : 0.0;
      th(m_dampBegin + 1) = soil.damping_Nspm(toe) / m_z;
      break;
    case DampingTie::SmithJ: {
      const double all = skinS + soil.ultimate_N(toe);
      th(m_dampBegin) = all > 0.0 ? (skinD + soil.damping_Nspm(toe)) / all / jScale : 0.0;
      break;
    }
    case DampingTie::PerElement:
      for (int i = m_first; i < m_n; ++i) th(m_dampBegin + i - m_first) = soil.damping_Nspm(i) / m_z;
      break;
  }
  // Tied quakes: S0-weighted means (plain mean where no shear).
  auto mean = [&](int a, int b) {
    double w = 0.0, sum = 0.0, plain = 0.0;
    for (int i = a; i < b; ++i) {
      w += soil.ultimate_N(i);
      sum += soil.ultimate_N(i) * soil.quake_m(i);
      plain += soil.quake_m(i);
    }
    return w > 0.0 ? sum / w : (b > a ? plain / (b - a) : 0.0);
  };
  switch (m_opt.quakes) {
    case QuakeTie::SkinAndToe:
      th(m_quakeBegin) = mean(m_first, toe) / kQuakeUnit;
      th(m_quakeBegin + 1) = soil.quake_m(toe) / kQuakeUnit;
      break;
    case QuakeTie::Single:
      th(m_quakeBegin) = mean(m_first, m_n) / kQuakeUnit;
      break;
    case QuakeTie::PerElement:
      for (int i = m_first; i < m_n; ++i) th(m_quakeBegin + i - m_first) = soil.quake_m(i) / kQuakeUnit;
      break;
  }
  return th.cwiseMax(m_lower).cwiseMin(m_upper);
}

}  // namespace dm

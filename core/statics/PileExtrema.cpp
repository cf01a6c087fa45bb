#include "statics/PileExtrema.h"

#include <stdexcept>
#include <string>

namespace dm {

PileExtrema::PileExtrema(const SolverResult& r, const LumpedPile& mesh, const PileModel& pile, double timeOffset_s) {
  const Eigen::Index n = mesh.size();
  const Eigen::Index m = r.t.size();
  if (n < 2) throw std::invalid_argument("pile extrema: the mesh needs at least 2 points");
  if (m < 2) throw std::invalid_argument("pile extrema: the result needs at least 2 steps");
  if (pile.empty()) throw std::invalid_argument("pile extrema: the pile model is empty");
  if (mesh.depth_m.size() != n) throw std::invalid_argument("pile extrema: mesh depth_m must have n entries");
  const auto check = [&](const Eigen::MatrixXd& h, Eigen::Index rows, const char* name) {
    if (h.rows() != rows || h.cols() != m)
      throw std::invalid_argument(std::string("pile extrema: ") + name + " must be " + std::to_string(rows) + " x " +
                                  std::to_string(m) + " (histories stored), got " + std::to_string(h.rows()) + " x " +
                                  std::to_string(h.cols()));
  };
  check(r.u, n, "u");
  check(r.v, n, "v");
  check(r.springForce, n - 1, "springForce");
  check(r.staticSoil, n, "staticSoil");
  check(r.dampingSoil, n, "dampingSoil");
  if (r.topForce.size() != m) throw std::invalid_argument("pile extrema: topForce must have one value per step");

  const Eigen::Index sections = n + 1;
  m_depth.resize(sections);
  m_area.resize(sections);
  m_depth(0) = 0.0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) m_depth(i + 1) = mesh.depth_m(i);
  m_depth(n) = mesh.depth_m(n - 1);
  for (Eigen::Index s = 0; s < sections; ++s) m_area(s) = pile.segmentAt(m_depth(s)).area_m2;
  for (Eigen::VectorXd& v : m_value) v = Eigen::VectorXd::Zero(sections);
  for (Eigen::VectorXd& t : m_time) t = Eigen::VectorXd::Zero(sections);

  // Section s at step j: force, velocity and displacement (see the class comment for the sections).
  const auto state = [&](Eigen::Index s, Eigen::Index j, double& f, double& v, double& u) {
    if (s == 0) {
      f = r.topForce(j);
      v = r.v(0, j);
      u = r.u(0, j);
    } else if (s == n) {
      f = r.staticSoil(n - 1, j) + r.dampingSoil(n - 1, j);  // the toe reaction is the pile force at the toe
      v = r.v(n - 1, j);
      u = r.u(n - 1, j);
    } else {
      f = r.springForce(s - 1, j);
      v = 0.5 * (r.v(s - 1, j) + r.v(s, j));
      u = 0.5 * (r.u(s - 1, j) + r.u(s, j));
    }
  };
  const auto keep = [&](Kind k, Eigen::Index s, double value, double t) {
    if (value > m_value[k](s)) {
      m_value[k](s) = value;
      m_time[k](s) = t;
    }
  };
  for (Eigen::Index s = 0; s < sections; ++s) {
    double energy = 0.0, fPrev = 0.0, vPrev = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      double f = 0.0, v = 0.0, u = 0.0;
      state(s, j, f, v, u);
      const double t = r.t(j) + timeOffset_s;
      if (j > 0) energy += 0.5 * (r.t(j) - r.t(j - 1)) * (fPrev * vPrev + f * v);  // E = int F v dt
      fPrev = f;
      vPrev = v;
      keep(Compression, s, f, t);
      keep(Tension, s, -f, t);
      keep(Velocity, s, v, t);
      keep(Displacement, s, u, t);
      keep(Energy, s, energy, t);
    }
  }
}

Eigen::VectorXd PileExtrema::maxCompressionStress() const {
  return (m_value[Compression].array() / m_area.array()).matrix();
}

Eigen::VectorXd PileExtrema::maxTensionStress() const { return (m_value[Tension].array() / m_area.array()).matrix(); }

PileExtrema::Peak PileExtrema::peak(Kind kind, bool perArea) const {
  Peak p;
  for (Eigen::Index s = 0; s < m_depth.size(); ++s) {
    const double value = perArea ? m_value[kind](s) / m_area(s) : m_value[kind](s);
    if (value > p.value) p = {value, m_depth(s), m_time[kind](s)};
  }
  return p;
}

}  // namespace dm

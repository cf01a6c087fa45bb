#include "rsa/RestStateSolver.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dm {

void RestStateOptions::validate() const {
  if (!(relativeTolerance > 0.0 && relativeTolerance < 1e-2))
    throw std::invalid_argument("rest state: relativeTolerance must be in (0, 0.01)");
  if (maxIterations < 1 || maxIterations > 10000)
    throw std::invalid_argument("rest state: maxIterations must be in [1, 10000]");
}

RestStateSolver::RestStateSolver(Eigen::VectorXd chainStiffness_Npm, RestStateOptions options)
    : m_k(std::move(chainStiffness_Npm)), m_options(options) {
  m_options.validate();
  if (m_k.size() < 1) throw std::invalid_argument("rest state: the pile needs at least 2 nodes");
  if (!m_k.allFinite() || (m_k.array() <= 0.0).any())
    throw std::invalid_argument("rest state: pile spring stiffnesses must be finite and positive");
}

namespace {
// Central-difference step for the soil tangent, m: far below any quake (mm) and far above rounding at
// displacements of the order of a set (cm).
constexpr double kTangentStep_m = 1e-8;
}  // namespace

RestState RestStateSolver::solve(const std::vector<RestSpring>& springs, const Eigen::Ref<const Eigen::VectorXd>& start,
                                 double t_s) const {
  const int n = nodes();
  double scale = 0.0;
  for (const RestSpring& s : springs) {
    if (!s.law) throw std::invalid_argument("rest state: a spring without a law");
    if (s.node < 0 || s.node >= n) throw std::invalid_argument("rest state: spring node out of range");
    scale = std::max(scale, s.law->ultimate());
  }
  if (start.size() != 0 && start.size() != n) throw std::invalid_argument("rest state: start has the wrong size");
  const double tol = m_options.relativeTolerance * std::max(scale, 1.0);

  RestState rs;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  if (start.size() == n) u = start;
  Eigen::VectorXd soil(n), tangent(n), r(n);
  // Out-of-balance node forces (internal + soil; the head is free) and, with \p withTangent, the soil tangents.
  const auto residual = [&](const Eigen::VectorXd& x, bool withTangent) {
    soil.setZero();
    if (withTangent) tangent.setZero();
    for (const RestSpring& s : springs) {
      const double xi = x(s.node);
      soil(s.node) += s.law->trial(xi, 0.0, t_s).staticForce;
      if (withTangent) {
        const double up = s.law->trial(xi + kTangentStep_m, 0.0, t_s).staticForce;
        const double dn = s.law->trial(xi - kTangentStep_m, 0.0, t_s).staticForce;
        tangent(s.node) += std::max(0.0, (up - dn) / (2.0 * kTangentStep_m));
      }
    }
    Eigen::VectorXd out = soil;
    for (int i = 0; i + 1 < n; ++i) {
      const double f = m_k(i) * (x(i) - x(i + 1));  // compression positive (A1.5)
      out(i) += f;
      out(i + 1) -= f;
    }
    return out;
  };

  r = residual(u, true);
  double norm = r.cwiseAbs().maxCoeff();
  const double kMax = m_k.maxCoeff();
  Eigen::VectorXd safe = Eigen::VectorXd::Zero(n);  // the laws' unloading stiffnesses, for the fallback step
  for (const RestSpring& s : springs) safe(s.node) += s.law->unloadingStiffness();
  // Thomas algorithm for (K + diag(soil)) du = -r; a tiny regularization keeps it invertible where no
  // spring holds (the step then moves the pile as a body).
  const auto step = [&](const Eigen::VectorXd& soilTangent) {
    const double reg = 1e-12 * kMax;
    Eigen::VectorXd diag(n), c(n), d(n), du(n);
    for (int i = 0; i < n; ++i)
      diag(i) = (i > 0 ? m_k(i - 1) : 0.0) + (i + 1 < n ? m_k(i) : 0.0) + soilTangent(i) + reg;
    c(0) = n > 1 ? -m_k(0) / diag(0) : 0.0;
    d(0) = -r(0) / diag(0);
    for (int i = 1; i < n; ++i) {
      const double den = diag(i) + m_k(i - 1) * c(i - 1);
      c(i) = i + 1 < n ? -m_k(i) / den : 0.0;
      d(i) = (-r(i) + m_k(i - 1) * d(i - 1)) / den;
    }
    du(n - 1) = d(n - 1);
    for (int i = n - 2; i >= 0; --i) du(i) = d(i) - c(i) * du(i + 1);
    return du;
  };
  int it = 0;
  bool stalled = false;
  for (; it < m_options.maxIterations && norm > tol; ++it) {
    // Newton on the current tangent, taken when it reduces the largest node force. Otherwise (a branch
    // change overshoots) the step on the stiffer of the current and the unloading stiffness: with every
    // slope of the law below it, that step cannot overshoot the convex energy's minimum (the initial-stiffness
    // method), so it always makes progress.
    Eigen::VectorXd trialU = u + step(tangent);
    Eigen::VectorXd trialR = residual(trialU, false);
    if (trialR.cwiseAbs().maxCoeff() >= norm) {
      trialU = u + step(tangent.cwiseMax(safe));
      trialR = residual(trialU, false);
      if (!(trialR.cwiseAbs().maxCoeff() < norm) && safe.sum() <= 0.0) {
        stalled = true;
        ++it;
        break;
      }
    }
    u = trialU;
    r = residual(u, true);
    norm = r.cwiseAbs().maxCoeff();
  }

  rs.iterations = it;
  rs.displacement_m = u;
  rs.maxNodeForce_N = norm;
  rs.pileForce_N.resize(n - 1);
  for (int i = 0; i + 1 < n; ++i) rs.pileForce_N(i) = m_k(i) * (u(i) - u(i + 1));
  rs.springForce_N.resize(static_cast<Eigen::Index>(springs.size()));
  for (std::size_t j = 0; j < springs.size(); ++j)
    rs.springForce_N(static_cast<Eigen::Index>(j)) = springs[j].law->trial(u(springs[j].node), 0.0, t_s).staticForce;
  double holding = 0.0;  // soil tangent left: zero means nothing holds the pile
  {
    (void)residual(u, true);
    holding = tangent.sum();
  }
  std::ostringstream msg;
  if (norm <= tol) {
    rs.termination = RestStateTermination::Converged;
    msg << "rest state converged in " << it << " Newton steps, largest node force " << norm << " N (tolerance " << tol
        << " N)";
  } else if (holding <= 0.0 || stalled) {
    rs.termination = RestStateTermination::NoEquilibrium;
    msg << "no rest state: after " << it << " Newton steps a node force of " << norm << " N is left (tolerance " << tol
        << " N) and "
        << (holding <= 0.0 ? "no soil spring holds the pile (all yield or have lifted off)" : "no step reduces it");
  } else {
    rs.termination = RestStateTermination::IterationLimit;
    msg << "rest state not converged in " << it << " Newton steps: largest node force " << norm << " N (tolerance "
        << tol << " N)";
  }
  rs.message = msg.str();
  return rs;
}

}  // namespace dm

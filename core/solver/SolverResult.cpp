#include "solver/SolverResult.h"

#include <cmath>
#include <stdexcept>

namespace dm {

const char* toString(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged:
      return "converged";
    case SolverStatus::IterationLimit:
      return "iteration limit reached on some steps";
    case SolverStatus::NonFinite:
      return "non-finite or diverging solution";
    case SolverStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

void validateSolverInput(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input) {
  if (t.size() != input.size()) throw std::invalid_argument("solver input: time and value sizes differ");
  if (t.size() < 2) throw std::invalid_argument("solver input needs at least 2 samples");
  // One pass without branches (the matcher checks the same input on every run), then the rule that failed.
  const Eigen::Index n = t.size();
  bool finite = std::isfinite(t(0)) && std::isfinite(input(0));
  bool increasing = true;
  for (Eigen::Index k = 1; k < n; ++k) {
    finite &= std::isfinite(input(k)) && std::isfinite(t(k));
    increasing &= t(k) > t(k - 1);
  }
  if (!finite) throw std::invalid_argument("solver input contains NaN or Inf");
  if (!increasing) throw std::invalid_argument("solver input time must be strictly increasing");
}

void SolverResult::start(int points, int stepCount, double step, bool histories) {
  status = SolverStatus::Converged;
  message.clear();
  iterations = 0;
  unconvergedSteps = 0;
  dt = step;
  t = Eigen::VectorXd::LinSpaced(stepCount, 0.0, step * (stepCount - 1));
  topForce.resize(stepCount);
  topVelocity.resize(stepCount);
  topDisplacement.resize(stepCount);
  if (!histories) return;
  u.resize(points, stepCount);
  v.resize(points, stepCount);
  a.resize(points, stepCount);
  springForce.resize(points - 1, stepCount);
  staticSoil.resize(points, stepCount);
  dampingSoil.resize(points, stepCount);
}

void SolverResult::truncate(int m) {
  t.conservativeResize(m);
  topForce.conservativeResize(m);
  topVelocity.conservativeResize(m);
  topDisplacement.conservativeResize(m);
  for (Eigen::MatrixXd* h : {&u, &v, &a, &springForce, &staticSoil, &dampingSoil})
    if (h->cols() > m) h->conservativeResize(Eigen::NoChange, m);
}

}  // namespace dm

#include "match/Optimizer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <Eigen/Cholesky>

#include "match/BoundedLeastSquares.h"

namespace dm {

void OptimizerParams::validate() const {
  parameterization.validate();
  if (maxIterations < 1 || maxIterations > 10000) throw std::invalid_argument("maxIterations must be in [1, 10000]");
  if (restarts < 0 || restarts > 100) throw std::invalid_argument("restarts must be in [0, 100]");
  if (!(smoothness >= 0.0) || !std::isfinite(smoothness)) throw std::invalid_argument("smoothness must be >= 0");
  if (!(rangeTolerance > 0.0) || rangeTolerance > 10.0)
    throw std::invalid_argument("rangeTolerance must be in (0, 10]");
  if (!(profilePenalty > 0.0) || !std::isfinite(profilePenalty))
    throw std::invalid_argument("profilePenalty must be > 0 and finite");
  if (!(timeLimit_s > 0.0)) throw std::invalid_argument("timeLimit_s must be > 0");
  if (!(lateWeight > 0.0) || lateWeight > 100.0) throw std::invalid_argument("lateWeight must be in (0, 100]");
}

const char* toString(OptimizerStatus s) {
  switch (s) {
    case OptimizerStatus::Converged:
      return "converged";
    case OptimizerStatus::IterationLimit:
      return "iteration limit";
    case OptimizerStatus::TimeLimit:
      return "time limit";
    case OptimizerStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

MatchStatus OptimizerResult::matchStatus() const {
  switch (status) {
    case OptimizerStatus::Cancelled:
      return MatchStatus::Cancelled;
    case OptimizerStatus::TimeLimit:
      return MatchStatus::TimeLimit;
    case OptimizerStatus::IterationLimit:
      return MatchStatus::IterationLimit;
    case OptimizerStatus::Converged:
      break;
  }
  // Converged: which of the minimizer's convergence criteria stopped the best start.
  switch (termination) {
    case LeastSquaresTermination::NoDescentStep:
      return MatchStatus::NoDescentStep;
    case LeastSquaresTermination::AllAtBounds:
      return MatchStatus::AllAtBounds;
    case LeastSquaresTermination::MaxIterations:  // not a convergence criterion; status says converged
    case LeastSquaresTermination::Stopped:
    case LeastSquaresTermination::FunctionTolerance:
      break;
  }
  return MatchStatus::FunctionTolerance;
}

namespace {

using Clock = std::chrono::steady_clock;

// An optional equality target on the total (or toe, or shaft) shear, for profiling.
struct Target {
  enum Kind { None, Total, Toe, Shaft } kind = None;
  double value_N = 0.0;
};

// Least-squares problem: residuals of the force misfit, smoothness rows and an optional target row.
class Problem {
 public:
  Problem(const ForwardModel& model, const SoilParameterization& par, const OptimizerParams& p,
          const ModelExtension* extension, const Progress* progress, Clock::time_point deadline)
      : m_model(model), m_par(par), m_p(p), m_ext(extension), m_progress(progress), m_deadline(deadline) {
    m_lower = par.lower();
    m_upper = par.upper();
    if (m_ext) {  // theta = [soil unknowns, extension unknowns]
      m_lower.conservativeResize(par.size() + m_ext->size());
      m_upper.conservativeResize(par.size() + m_ext->size());
      m_lower.tail(m_ext->size()) = m_ext->lower();
      m_upper.tail(m_ext->size()) = m_ext->upper();
    }
    m_k = static_cast<int>(model.time().size());
    m_scale = 1.0 / (model.maxMeasuredForce() * std::sqrt(static_cast<double>(m_k)));
    // Residual weights: the part after t_m + 2L/c, where the toe reflection returns and shear separates
    // from damping (Ch. II.5), counts lateWeight times.
    m_weight = Eigen::VectorXd::Ones(m_k);
    const double tn = model.windows().ti(model.elements());
    for (int k = 0; k < m_k; ++k)
      if (model.time()(k) > tn) m_weight(k) = p.lateWeight;
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    m_threads = p.threads > 0 ? p.threads : static_cast<int>(std::min(hw, 4u));
  }
  int rows() const { return m_k + smoothRows() + 1; }
  int smoothRows() const { return std::max(0, m_par.shearCount() - 2); }  // skin neighbours, toe excluded
  bool stop() const { return (m_progress && m_progress->cancelled()) || Clock::now() > m_deadline; }
  bool cancelled() const { return m_progress && m_progress->cancelled(); }
  int runs() const { return m_runs.load(); }
  int threads() const { return m_threads; }
  const Eigen::VectorXd& lower() const { return m_lower; }
  const Eigen::VectorXd& upper() const { return m_upper; }
  SoilParameters soil(const Eigen::VectorXd& th) const { return m_par.toSoil(th.head(m_par.size())); }
  Eigen::VectorXd computedForce(const Eigen::VectorXd& th) const {
    const SoilParameters soil = this->soil(th);
    if (m_ext) return m_ext->simulateForce(soil, th.tail(m_ext->size()));
    return m_model.simulateForce(m_model.soilModel(soil));
  }

  // Residual vector: normalized force misfit, smoothness rows and the optional target row.
  void residual(const Eigen::VectorXd& th, const Target& target, Eigen::VectorXd& r) const {
    r.resize(rows());
    const SoilParameters soil = this->soil(th);
    const Eigen::VectorXd fc = computedForce(th);
    ++m_runs;
    r.head(m_k) = (m_model.measuredForce() - fc).cwiseProduct(m_weight) * m_scale;
    const double w = m_p.smoothness;
    for (int j = 0; j < smoothRows(); ++j) r(m_k + j) = w * (th(j + 1) - th(j));
    double tr = 0.0;
    if (target.kind != Target::None) {
      const int n = soil.size();
      double s = 0.0;
      if (target.kind == Target::Total) s = soil.totalUltimate();
      if (target.kind == Target::Toe) s = soil.ultimate_N(n - 1);
      if (target.kind == Target::Shaft) s = soil.totalUltimate() - soil.ultimate_N(n - 1);
      tr = m_p.profilePenalty * (s - target.value_N) / m_model.maxMeasuredForce();
    }
    r(rows() - 1) = tr;
  }
  double misfit(const Eigen::VectorXd& r) const { return r.head(m_k).norm(); }  // RMS of normalized error

 private:
  const ForwardModel& m_model;
  const SoilParameterization& m_par;
  const OptimizerParams& m_p;
  const ModelExtension* m_ext;
  const Progress* m_progress;
  Clock::time_point m_deadline;
  int m_k = 0;
  double m_scale = 1.0;
  Eigen::VectorXd m_weight;
  Eigen::VectorXd m_lower, m_upper;
  mutable std::atomic<int> m_runs{0};
  int m_threads = 1;
};

struct FitResult {
  Eigen::VectorXd theta;
  Eigen::MatrixXd jacobian;  //!< at the last linearization point
  double cost = 0.0;
  double misfit = 0.0;
  int iterations = 0;
  bool stopped = false;
  bool converged = false;
  LeastSquaresTermination termination = LeastSquaresTermination::MaxIterations;
  std::string message;  //!< the minimizer's stop criterion with its numbers
};

// One start of the bounded Levenberg-Marquardt (BoundedLeastSquares.h) on the problem's residual.
FitResult levenbergMarquardt(Problem& prob, const Eigen::VectorXd& theta, const Target& target, int maxIterations,
                             const Progress* progress, int start) {
  LeastSquaresOptions options;
  options.maxIterations = maxIterations;
  options.threads = prob.threads();
  LeastSquaresCallbacks callbacks;
  callbacks.stop = [&] { return prob.stop(); };
  if (progress && progress->optimizerSnapshot)
    callbacks.accepted = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& r, int iteration) {
      OptimizerSnapshot snap{prob.soil(x), prob.misfit(r), iteration, start};
      progress->post(snap);
    };
  const LeastSquaresSummary s =
      solveBoundedLeastSquares([&](const Eigen::VectorXd& x, Eigen::VectorXd& r) { prob.residual(x, target, r); },
                               theta, prob.lower(), prob.upper(), options, callbacks);
  FitResult out;
  out.theta = s.x;
  out.jacobian = s.jacobian;
  out.cost = s.cost;
  out.misfit = prob.misfit(s.residual);
  out.iterations = s.iterations;
  out.stopped = s.termination == LeastSquaresTermination::Stopped;
  out.converged = s.converged();
  out.termination = s.termination;
  out.message = s.message;
  return out;
}

// Gradient of the profiled quantity (total, toe or shaft shear) with respect to theta.
Eigen::VectorXd quantityGradient(const SoilParameterization& par, int size, Target::Kind kind) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(size);
  const int first = par.shearBegin();
  const int count = par.shearCount();
  if (kind == Target::Total) a.segment(first, count).setConstant(par.shearScale());
  if (kind == Target::Toe) a(first + count - 1) = par.shearScale();
  if (kind == Target::Shaft) a.segment(first, count - 1).setConstant(par.shearScale());
  return a;
}

// Range of a quantity Q over near-equivalent matches (misfit <= threshold). A linearized profile gives the
// half-width: at the optimum, constraining Q to Q* + dQ raises the squared misfit by dQ^2 / (a' H^-1 a)
// (Gauss-Newton H = J'J over the free unknowns). Each end is then checked by a constrained refit and
// corrected once, assuming the misfit grows quadratically; the physical limit Q >= 0 is respected.
std::array<double, 2> profile(Problem& prob, const SoilParameterization& par, const FitResult& best,
                              const Eigen::MatrixXd& J, Target::Kind kind, double bestValue, double threshold,
                              int iterations) {
  std::array<double, 2> range{bestValue, bestValue};
  const int p = static_cast<int>(best.theta.size());
  const Eigen::VectorXd a = quantityGradient(par, p, kind);
  std::vector<int> freeIdx;
  for (int k = 0; k < p; ++k)
    if (best.theta(k) > prob.lower()(k) + 1e-9 && best.theta(k) < prob.upper()(k) - 1e-9) freeIdx.push_back(k);
  const int f = static_cast<int>(freeIdx.size());
  if (f == 0) return range;
  Eigen::MatrixXd Jf(J.rows(), f);
  Eigen::VectorXd af(f);
  for (int c = 0; c < f; ++c) {
    Jf.col(c) = J.col(freeIdx[c]);
    af(c) = a(freeIdx[c]);
  }
  Eigen::MatrixXd H = Jf.transpose() * Jf;
  H.diagonal().array() += 1e-9 * std::max(H.diagonal().maxCoeff(), 1e-30);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
  const Eigen::VectorXd hinvA = ldlt.solve(af);
  const double sigma2 = af.dot(hinvA);
  if (!(sigma2 > 0.0)) return range;
  const double m0 = best.misfit;
  const double excess = threshold * threshold - m0 * m0;
  const double dq = std::sqrt(excess * sigma2);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    const double limit = sign < 0.0 ? bestValue : std::numeric_limits<double>::infinity();  // Q >= 0
    double trialDq = std::min(dq, limit);
    if (!(trialDq > 0.0)) continue;
    // The rise of the squared misfit when Q is held at Q* + sign * w (a constrained refit from the linear step).
    const auto rise = [&](double w, double& out) {
      Eigen::VectorXd th = best.theta;
      for (int c = 0; c < f; ++c) th(freeIdx[c]) += sign * w * hinvA(c) / sigma2;
      const FitResult fr = levenbergMarquardt(prob, th, Target{kind, bestValue + sign * w}, iterations, nullptr, -1);
      out = fr.misfit * fr.misfit - m0 * m0;
      return !fr.stopped;
    };
    double r = 0.0;
    if (!rise(trialDq, r)) return range;
    // Where the linear step lands far outside the near-equivalent band (a nearly singular J'J, e.g. a toe
    // whose S0 and quake trade off when it is not mobilized), one quadratic correction capped at 1/4 kept a
    // width hundreds of times too wide (twins set 17: toe up to 3.5 MN for 0.44 MN). Step back towards the
    // band first, at most kMaxSteps refits, so the final quadratic correction starts from inside its range.
    constexpr int kMaxSteps = 4;
    for (int step = 0; step < kMaxSteps && r > 16.0 * excess; ++step) {
      trialDq *= std::max(std::sqrt(excess / r), 1.0 / 64.0);
      if (!rise(trialDq, r)) return range;
    }
    double width = trialDq;
    if (r > 0.0) width = trialDq * std::clamp(std::sqrt(excess / r), 0.25, 4.0);
    width = std::min(width, limit);
    range[side] = bestValue + sign * width;
  }
  return range;
}

}  // namespace

Optimizer::Optimizer(const ForwardModel& model, OptimizerParams params, const ModelExtension* extension)
    : m_model(model), m_params(params), m_extension(extension) {
  m_params.validate();
}

OptimizerResult Optimizer::run(const SoilParameters& start, const Progress* progress) const {
  if (m_extension) throw std::invalid_argument("the optimizer has an extension: give its start values");
  return run(start, Eigen::VectorXd(), progress);
}

OptimizerResult Optimizer::run(const SoilParameters& start, const Eigen::VectorXd& extensionStart,
                               const Progress* progress) const {
  const int extra = m_extension ? m_extension->size() : 0;
  if (extensionStart.size() != extra)
    throw std::invalid_argument("the extension start has " + std::to_string(extensionStart.size()) +
                                " values, the extension " + std::to_string(extra));
  const auto t0 = Clock::now();
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(m_params.timeLimit_s));
  const int n = m_model.elements();
  if (start.size() != n) throw std::invalid_argument("optimizer start has the wrong number of elements");
  start.validate();
  const SoilParameterization par(n, m_model.maxMeasuredForce(), m_model.blow().impedance_Nspm,
                                 m_params.parameterization);
  Problem prob(m_model, par, m_params, m_extension, progress, deadline);

  OptimizerResult res;
  // Start points: the given one, then seeded perturbations (redistribute shear, rescale damping and quakes).
  std::mt19937_64 rng(m_params.seed);
  std::uniform_real_distribution<double> u(0.6, 1.5);
  Eigen::VectorXd theta0(par.size() + extra);
  theta0.head(par.size()) = par.fromSoil(start);
  if (extra) theta0.tail(extra) = extensionStart.cwiseMax(prob.lower().tail(extra)).cwiseMin(prob.upper().tail(extra));
  FitResult best;
  best.cost = std::numeric_limits<double>::infinity();
  std::vector<FitResult> fits;
  for (int s = 0; s <= m_params.restarts; ++s) {
    Eigen::VectorXd th = theta0;
    if (s > 0)
      for (int k = 0; k < th.size(); ++k) th(k) *= u(rng);
    const FitResult fr = levenbergMarquardt(prob, th, Target{}, m_params.maxIterations, progress, s);
    res.iterations += fr.iterations;
    fits.push_back(fr);
    if (fr.cost < best.cost) best = fr;
    if (fr.stopped) break;
    if (progress) progress->notify(0.6 * (s + 1) / (m_params.restarts + 1), "fitting");
  }
  const bool stoppedEarly = prob.stop();

  Solution& sol = res.solution;
  sol.name = "automatic";
  sol.method = "auto";
  sol.soil = prob.soil(best.theta);
  if (extra) res.extension = best.theta.tail(extra);
  sol.precompression_N = m_model.blow().precompression_N;
  res.rmsMisfit = best.misfit;

  // Capacity, toe and shaft ranges over near-equivalent matches: multi-start solutions and profiles.
  const double threshold = best.misfit * (1.0 + m_params.rangeTolerance);
  const double sp = sol.staticPrecompression();
  std::array<double, 2> total{sol.shearTotal(), sol.shearTotal()};
  std::array<double, 2> toe{sol.toe(), sol.toe()};
  std::array<double, 2> shaft{sol.shaft(), sol.shaft()};
  for (const FitResult& fr : fits) {
    if (fr.misfit > threshold) continue;
    const SoilParameters s = prob.soil(fr.theta);
    const double t = s.totalUltimate();
    const double tt = s.ultimate_N(n - 1);
    total = {std::min(total[0], t), std::max(total[1], t)};
    toe = {std::min(toe[0], tt), std::max(toe[1], tt)};
    shaft = {std::min(shaft[0], t - tt), std::max(shaft[1], t - tt)};
  }
  if (m_params.computeRanges && !stoppedEarly && best.jacobian.size() > 0) {
    if (progress) progress->notify(0.7, "capacity, toe and shaft ranges");
    const int it = std::max(6, m_params.maxIterations / 8);
    const auto pt = profile(prob, par, best, best.jacobian, Target::Total, sol.shearTotal(), threshold, it);
    const auto pToe = profile(prob, par, best, best.jacobian, Target::Toe, sol.toe(), threshold, it);
    const auto pShaft = profile(prob, par, best, best.jacobian, Target::Shaft, sol.shaft(), threshold, it);
    total = {std::min(total[0], pt[0]), std::max(total[1], pt[1])};
    toe = {std::min(toe[0], pToe[0]), std::max(toe[1], pToe[1])};
    shaft = {std::min(shaft[0], pShaft[0]), std::max(shaft[1], pShaft[1])};
  }
  if (stoppedEarly) {
    // Stopped before convergence (time limit, cancel): no profile was run, and the multi-start spread
    // alone would collapse to a point that need not hold the truth. The range is not known ({0, 0}).
    sol.capacityRange_N = {0.0, 0.0};
    sol.toeRange_N = {0.0, 0.0};
    sol.shaftRange_N = {0.0, 0.0};
  } else {
    sol.capacityRange_N = {total[0] + sp, total[1] + sp};
    sol.toeRange_N = toe;
    sol.shaftRange_N = shaft;
  }

  if (progress) progress->notify(0.95, "final analysis");
  // Final analysis with histories for the reported quality and damping.
  const SolverResult final =
      m_extension ? m_extension->simulate(sol.soil, res.extension) : m_model.simulate(m_model.soilModel(sol.soil));
  sol.quality = m_extension ? m_extension->quality(final, res.extension) : m_model.quality(final);
  double maxD = 0.0;
  for (Eigen::Index i = 0; i < final.dampingSoil.rows(); ++i) maxD += final.dampingSoil.row(i).cwiseAbs().maxCoeff();
  sol.maxDamping_N = maxD;
  sol.iterations = res.iterations;
  res.forwardRuns = prob.runs() + 1;
  sol.runtime_s = std::chrono::duration<double>(Clock::now() - t0).count();

  if (prob.cancelled()) {
    res.status = OptimizerStatus::Cancelled;
    res.stopReason = "cancelled by the user; the last accepted parameters are kept";
  } else if (stoppedEarly) {
    res.status = OptimizerStatus::TimeLimit;
    std::ostringstream limit;
    limit << m_params.timeLimit_s;
    res.stopReason =
        "time limit of " + limit.str() + " s reached before convergence: no capacity, toe or shaft range is given";
  } else if (!best.converged) {
    res.status = OptimizerStatus::IterationLimit;
    res.stopReason = best.message;
  } else {
    res.stopReason = best.message;  // the criterion that stopped the best start, with its numbers
  }
  res.termination = best.termination;
  return res;
}

}  // namespace dm

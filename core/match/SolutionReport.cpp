#include "match/SolutionReport.h"

#include <algorithm>

#include "diagnose/EffectExtension.h"
#include "match/ForwardModel.h"
#include "simplified/SimplifiedMethods.h"
#include "statics/StaticAnalysis.h"

namespace dm {

void completeMatchReport(const ForwardModel& model, const BlowSignals& blow, double caseDamping, MatchReport& report) {
  const int elements = model.elements();
  report.solution.pileModel = model.pileModel();
  report.solution.soilTop_m = model.params().soilTop_m;
  report.elementDepth_m.resize(static_cast<std::size_t>(elements));
  report.elementTopDepth_m.resize(static_cast<std::size_t>(elements));
  for (int e = 0; e < elements; ++e) {
    report.elementDepth_m[static_cast<std::size_t>(e)] = model.elementDepth(e);
    report.elementTopDepth_m[static_cast<std::size_t>(e)] = model.elementMap().topDepth(e);
  }
  report.phases = simplifiedPhases(blow, caseDamping);
  const SolverResult fin = report.effects.empty()
                               ? model.simulate(model.soilModel(report.solution.soil))
                               : EffectExtension::simulate(model, report.solution.soil, report.effects);
  report.maxTopDisplacement_m = fin.topDisplacement.maxCoeff();
  if (report.solution.shearTotal() > 0.0 && !report.effects.changesStatics()) {
    StaticAnalysisParams sp;
    sp.topSoil = true;  // the parameterization already keeps element 0 free of soil
    const SoilParameters mesh = model.pileMeshParameters(report.solution.soil);
    const double Sp = std::max(0.0, blow.precompression_N);  // a slightly negative pick is zero-line noise
    // Where S_p sits: before impact the precompression loads the soil statically, and the springs found
    // by matching have the static stiffness S0/q (a preloaded elastic-plastic spring keeps its stiffness).
    // So S_p distributes as the elastic load test under P = S_p (A2); the thesis's alternative is "in
    // proportion to S0" (A3.7), which overloads the toe of a stiff-shaft pile.
    const StaticCurve elastic = StaticAnalysis(sp).run(model.pile(), mesh);
    Eigen::VectorXd share = Eigen::VectorXd::Zero(mesh.size());
    if (Sp > 0.0 && elastic.points.size() >= 2) {
      std::size_t k = 1;
      while (k + 1 < elastic.points.size() && elastic.points[k].load_N < Sp) ++k;
      const StaticPoint& a = elastic.points[k - 1];
      const StaticPoint& b = elastic.points[k];
      const double w = b.load_N > a.load_N ? std::clamp((Sp - a.load_N) / (b.load_N - a.load_N), 0.0, 1.0) : 1.0;
      share = (1.0 - w) * a.soilForce_N + w * b.soilForce_N;
      if (share.sum() > 0.0) share *= Sp / share.sum();
    }
    // Back to soil elements (the inverse of the pile-mesh mapping).
    const Eigen::VectorXd elementShare =
        model.subdivisions() == 1 && model.params().soilTop_m < 0.0 ? share : model.elementMap().gather(share);
    report.solution.precompressionShare_N = elementShare;
    SoilParameters staticSoil = mesh;
    staticSoil.ultimate_N += share;
    report.staticCurve = StaticAnalysis(sp).run(model.pile(), staticSoil);
  }
}

MatchReport solutionReport(const BlowSignals& blow, const Solution& solution, MatchMethod method, double caseDamping) {
  const ForwardModel model(blow, forwardParamsOf(solution));  // as it was found
  MatchReport report;
  report.method = method;
  report.solution = solution;
  report.solution.precompressionShare_N.resize(0);  // distributed again below, as for a new match
  report.statusMessage = "not matched again: the stored solution \"" + solution.name + "\" (" + solution.method +
                         ") analysed on this blow";
  completeMatchReport(model, blow, caseDamping, report);
  return report;
}

}  // namespace dm

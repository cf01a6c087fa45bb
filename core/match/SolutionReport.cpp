#include "match/SolutionReport.h"

#include <algorithm>
#include <stdexcept>

#include "diagnose/EffectExtension.h"
#include "match/ForwardModel.h"
#include "simplified/SimplifiedMethods.h"
#include "statics/StaticAnalysis.h"

namespace dm {

void completeMatchReport(const ForwardModel& model, const BlowSignals& blow, double caseDamping, MatchReport& report,
                         double tensionRatio) {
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
  report.finalTopDisplacement_m = fin.topDisplacement(fin.topDisplacement.size() - 1);
  report.tensionRatio = tensionRatio;
  report.upliftCurve = StaticCurve{};
  // An effect may run on another mesh (its histories then do not fit the model's pile): no extrema then.
  report.extrema = fin.v.rows() == model.meshPoints() && fin.steps() >= 2
                       ? PileExtrema(fin, model.pile(), blow.pile, model.analysisStart())
                       : PileExtrema{};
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
    // The uplift test on the same static skin (toe excluded), scaled by the user's ratio.
    sp.tensionRatio = tensionRatio;
    Eigen::VectorXd skin = staticSoil.ultimate_N;
    skin(skin.size() - 1) = 0.0;
    if (skin.sum() > 0.0) report.upliftCurve = StaticAnalysis(sp).uplift(model.pile(), skin, staticSoil.quake_m);
  }
}

MatchReport solutionReport(const BlowSignals& blow, const Solution& solution, MatchMethod method, double caseDamping,
                           double tensionRatio) {
  const ForwardModel model(blow, forwardParamsOf(solution));  // as it was found
  MatchReport report;
  report.method = method;
  report.solution = solution;
  report.solution.precompressionShare_N.resize(0);  // distributed again below, as for a new match
  report.statusMessage = "not matched again: the stored solution \"" + solution.name + "\" (" + solution.method +
                         ") analysed on this blow";
  completeMatchReport(model, blow, caseDamping, report, tensionRatio);
  return report;
}

ResultsTable resultsTableOf(const MatchReport& report, const BlowSignals& blow, ResultsTableParams params) {
  const int n = report.solution.soil.size();
  if (report.elementDepth_m.size() != static_cast<std::size_t>(n))
    throw std::invalid_argument("results table: the report has no element depths for its solution");
  const Eigen::VectorXd bottom = Eigen::Map<const Eigen::VectorXd>(report.elementDepth_m.data(), n);
  const Eigen::VectorXd top =
      report.elementTopDepth_m.size() == report.elementDepth_m.size()
          ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(report.elementTopDepth_m.data(), n))
          : bottom;
  if (params.toeArea_m2 == 0.0 && !blow.pile.empty())
    params.toeArea_m2 = blow.pile.segmentAt(blow.pile.length()).area_m2;
  return ResultsTable::build(report.solution.soil, top, bottom, blow.impedance_Nspm, report.maxTopDisplacement_m,
                             report.finalTopDisplacement_m, params);
}

}  // namespace dm

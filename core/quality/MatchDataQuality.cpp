#include "quality/MatchDataQuality.h"

#include <algorithm>

#include "match/SolutionSignals.h"
#include "quality/ChannelSignals.h"
#include "quality/PdaQuantities.h"
#include "quality/QualityScreen.h"

namespace dm {

MatchDataQuality MatchDataQuality::assess(const Record& record, const BlowSignals& blow, const Solution& solution,
                                          int elements, const QualityLimits& limits, const ScreenOptions& options) {
  const QualityScreen screen(limits);
  MatchDataQuality out;
  out.report = screen.screen(record, blow, options);
  MatchScreenInput in;
  in.capacity_N = solution.capacity();
  in.fmx_N = PdaQuantities::compute(blow, nullptr).fmx_N;
  if (solution.soil.size() > 0) {
    in.toeQuake_m = solution.soil.quake_m(solution.soil.size() - 1);
    ForwardModelParams fp = forwardParamsOf(solution);  // the toe moved as in the solution's own model
    fp.elements = elements;
    const SolutionSignals sig = simulateSolution(blow, solution, fp);
    if (sig.toeDisplacement_m.size() > 0) in.maxToeDisplacement_m = sig.toeDisplacement_m.maxCoeff();
  }
  screen.addMatchChecks(out.report, in);
  std::vector<const QualityCheck*> flagged;
  for (const auto& c : out.report.checks())
    if (c.status != QualityStatus::Pass) flagged.push_back(&c);
  std::stable_sort(flagged.begin(), flagged.end(),
                   [](const QualityCheck* a, const QualityCheck* b) { return a->status > b->status; });
  for (const QualityCheck* c : flagged) out.warnings.push_back(c->name + " " + toString(c->status) + ": " + c->message);
  return out;
}

nlohmann::json MatchDataQuality::toJson() const { return report.toJson(true); }

std::string MatchDataQuality::capacityNote() const {
  const QualityStatus s = report.overall();
  std::string note = "data quality: " + toString(s);
  if (s != QualityStatus::Pass) note += " (" + report.summary(s) + ")";
  return note;
}

}  // namespace dm

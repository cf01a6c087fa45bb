#include "report/ProjectReportData.h"

#include <algorithm>
#include <stdexcept>

#include "match/SolutionReport.h"
#include "record/Conditioning.h"

namespace dm {

const ProjectSolution* chosenSolution(const ProjectBlow& blow) {
  if (const ProjectSolution* preferred = blow.preferredSolution()) return preferred;
  return blow.solutions.empty() ? nullptr : &blow.solutions.back();
}

ProjectReportData prepareProjectReport(const Project& project, std::vector<int> blows,
                                       const std::optional<LoadTestCurve>& loadTest, const std::string& date,
                                       const Progress* progress) {
  const int count = static_cast<int>(project.blows.size());
  if (blows.empty())
    for (int i = 0; i < count; ++i) blows.push_back(i);
  std::sort(blows.begin(), blows.end());
  blows.erase(std::unique(blows.begin(), blows.end()), blows.end());
  if (!blows.empty() && (blows.front() < 0 || blows.back() >= count))
    throw std::invalid_argument("project report: no blow " +
                                std::to_string(blows.front() < 0 ? blows.front() + 1 : blows.back() + 1));
  ProjectReportData out;
  out.name = project.name;
  out.notes = project.notes;
  out.site = project.site;
  out.date = date;
  for (std::size_t k = 0; k < blows.size(); ++k) {
    const ProjectBlow& b = project.blows[static_cast<std::size_t>(blows[k])];
    if (progress) progress->notify(static_cast<double>(k) / static_cast<double>(blows.size()), "blow " + b.record.blow);
    const ProjectSolution* s = chosenSolution(b);
    if (!s) {
      out.unmatched.push_back(blows[k]);
      continue;
    }
    // As the GUI's single-blow report: the stored solution analysed again, named as the Solutions dock does.
    const ConditioningParams cp = b.conditioning();
    const BlowSignals signals = condition(b.record, cp);
    const MatchMethod method = s->method == "thesis" ? MatchMethod::Thesis : MatchMethod::Auto;
    // A solution migrated without results (schema < 3) is evaluated on the blow first, as the Solutions
    // dock does (SolutionsController::evaluateMissing): the blow's S_p, then MQ and max D of its analysis.
    ProjectSolution chosen = *s;
    if (!chosen.hasResults) chosen.precompression_N = signals.precompression_N;
    MatchReport match = solutionReport(signals, chosen, method);
    match.solution.name = s->name;
    match.solution.method = s->method;
    MatchRequest request;
    request.method = method;
    request.elements = s->soil.size();
    request.pileModel = s->pileModel;
    BlowReportData d = completeBlowReport(b.record, b.recordPath, cp, signals, request, match, loadTest, date);
    if (!chosen.hasResults) {
      d.match.solution.quality = d.signals.quality;
      d.match.solution.maxDamping_N = d.signals.maxDamping_N.sum();
    }
    d.site = project.site;
    d.notes = b.notes;
    out.blows.push_back(std::move(d));
    out.blowIndex.push_back(blows[k]);
  }
  if (progress) progress->notify(1.0, "project report");
  return out;
}

}  // namespace dm

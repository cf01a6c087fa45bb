#include "site/SiteMatcher.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "quality/MatchDataQuality.h"
#include "record/Conditioning.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace dm {

SiteMatcher::SiteMatcher(SiteMatchOptions options) : m_options(options) { m_options.validate(); }

ProjectSolution SiteMatcher::solutionOf(const MatchReport& report, const std::string& origin) {
  ProjectSolution solution;
  static_cast<Solution&>(solution) = report.solution;
  solution.method = toString(report.method);
  solution.name = std::string(toString(report.method)) + " (" + origin + ")";
  solution.preferred = true;
  solution.hasResults = true;
  return solution;
}

std::vector<SiteBlowResult> SiteMatcher::matchEvent(SiteDatabase& db, std::int64_t eventId,
                                                    const BlowDone& done) const {
  const std::vector<SiteBlowSummary> blows = db.blowSummaries(eventId);
  std::vector<SiteBlowResult> out;
  for (std::size_t i = 0; i < blows.size(); i += static_cast<std::size_t>(m_options.every)) {
    if (m_options.skipMatched && blows[i].hasResult) continue;
    const SiteBlow blow = db.loadBlow(blows[i].id);
    ScreenOptions screen;
    screen.conditioning = blow.blow.conditioning();
    screen.finalSet_m = blow.blow.finalSet_m;
    BlowSignals signals;
    try {
      signals = condition(blow.blow.record, screen.conditioning);
    } catch (const std::invalid_argument& e) {
      throw SiteError(db.path(), "blow " + std::to_string(blow.number) + ": " + e.what());
    }
    MatchRequest request = m_options.request();
    request.embedment_m = blow.blow.embedment_m;
    const MatchReport report = matchBlow(signals, request);
    const MatchDataQuality quality =
        MatchDataQuality::assess(blow.blow.record, signals, report.solution, request.elements, {}, screen);
    const ProjectSolution solution = solutionOf(report, "site match");
    SiteResult result = SiteResult::of(solution, blow.blow.record.pile);
    result.dataQuality = quality.report.overall();
    SiteBlowResult stored;
    stored.blowId = blow.id;
    stored.number = blow.number;
    stored.depth_m = blow.depth_m;
    stored.solutionId = db.addSolution(blow.id, solution, result);
    stored.result = *db.result(stored.solutionId);
    if (done) done(stored);
    out.push_back(std::move(stored));
  }
  return out;
}

}  // namespace dm

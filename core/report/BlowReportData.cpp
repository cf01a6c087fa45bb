#include "report/BlowReportData.h"

#include "match/LoadTestCorrelation.h"
#include "quality/ChannelSignals.h"
#include "quality/QualityScreen.h"

namespace dm {

BlowReportData completeBlowReport(const Record& record, const std::string& recordPath,
                                  const ConditioningParams& conditioning, const BlowSignals& blow,
                                  const MatchRequest& request, const MatchReport& match,
                                  const std::optional<LoadTestCurve>& loadTest, const std::string& date) {
  BlowReportData d;
  d.recordPath = recordPath;
  d.record = record;
  d.conditioning = conditioning;
  d.blow = blow;
  d.delta = measuredDelta(blow);
  d.request = request;
  d.match = match;
  ForwardModelParams fp = forwardParamsOf(match.solution);
  fp.elements = request.elements;
  d.signals = simulateSolution(blow, match.solution, fp);
  fp.pileModel = PileModelKind::Lumped;  // the thesis routine's own model (App. A1)
  const ForwardModel model(blow, fp);
  d.thesis = ThesisRoutine(model, request.thesis).run();
  // Data quality and PDA quantities as the Data quality dock and `check` give them (issue #15): the blow's
  // own conditioning and observed set, default limits; the Case values with the J_c of the phases table.
  ScreenOptions screenOptions;
  screenOptions.conditioning = conditioning;
  screenOptions.finalSet_m = conditioning.finalSet_m;
  const QualityScreen screen;
  d.quality = screen.screen(record, blow, screenOptions);
  const ChannelSignals channels = ChannelSignals::of(record, blow, conditioning);
  PdaOptions pdaOptions;
  pdaOptions.caseDamping = request.caseDamping;
  d.pda = PdaQuantities::compute(blow, &channels, pdaOptions);
  MatchScreenInput matched;
  matched.capacity_N = match.solution.capacity();
  matched.fmx_N = d.pda.fmx_N;
  if (match.solution.soil.size() > 0) matched.toeQuake_m = match.solution.soil.quake_m(match.solution.soil.size() - 1);
  if (d.signals.toeDisplacement_m.size() > 0) matched.maxToeDisplacement_m = d.signals.toeDisplacement_m.maxCoeff();
  screen.addMatchChecks(d.quality, matched);
  d.loadTest = loadTest;
  if (loadTest && match.solution.shearTotal() > 0.0) d.correlation = correlateWithLoadTest(match, blow, *loadTest);
  d.date = date;
  return d;
}

BlowReportData prepareBlowReport(const Record& record, const std::string& recordPath, const MatchRequest& request,
                                 const std::optional<LoadTestCurve>& loadTest, const std::string& date,
                                 const Progress* progress) {
  const ConditioningParams conditioning;
  const BlowSignals blow = condition(record, conditioning);
  const MatchReport match = matchBlow(blow, request, progress);
  return completeBlowReport(record, recordPath, conditioning, blow, request, match, loadTest, date);
}

}  // namespace dm

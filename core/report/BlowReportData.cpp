#include "report/BlowReportData.h"

#include "match/LoadTestCorrelation.h"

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

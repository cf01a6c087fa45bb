#include "batch/BatchBlowJson.h"

#include "match/MatchReportJson.h"
#include "quality/MatchDataQuality.h"

namespace dm {

nlohmann::json batchBlowJson(const MatchReport& report, const Record& record, const BlowSignals& blow,
                             const std::string& recordPath, int elements, const ScreenOptions& screen) {
  nlohmann::json j = matchReportToJson(report, blow);
  const MatchDataQuality dq = MatchDataQuality::assess(record, blow, report.solution, elements, {}, screen);
  j["data_quality"] = dq.toJson();
  j["warnings"] = dq.warnings;
  j["record"] = recordPath;
  j["name"] = record.name;
  j["blow"] = record.blow;
  return j;
}

nlohmann::json capacitySummaryJson(const nlohmann::json& blowJson) {
  nlohmann::json s;
  for (const char* key : {"blow", "record", "capacity_N", "capacity_range_N", "max_damping_N", "match_quality"})
    s[key] = blowJson.at(key);
  return s;
}

}  // namespace dm

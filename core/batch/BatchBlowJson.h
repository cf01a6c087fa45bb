#pragma once
//! \file BatchBlowJson.h
//! The per-blow result object of `deltamatch-cli batch` (one element of its `blows`), the one definition for
//! the positional batch and for the per-row files of a manifest batch.

#include <string>

#include <nlohmann/json.hpp>

#include "match/BlowMatcher.h"
#include "quality/ScreenOptions.h"
#include "record/BlowSignals.h"
#include "record/Record.h"

namespace dm {

//! matchReportToJson plus data_quality and warnings (MatchDataQuality with \p elements and \p screen: the
//! conditioning and final set of a blow stored with them, as in a site), record (\p recordPath), name and blow
//! (from \p record).
nlohmann::json batchBlowJson(const MatchReport& report, const Record& record, const BlowSignals& blow,
                             const std::string& recordPath, int elements, const ScreenOptions& screen = {});

//! The blow's entry of capacity_by_blow, taken from its batchBlowJson object: blow, record, capacity_N,
//! capacity_range_N (null where no range was searched), max_damping_N, match_quality.
nlohmann::json capacitySummaryJson(const nlohmann::json& blowJson);

}  // namespace dm

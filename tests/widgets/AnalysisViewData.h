#pragma once
// Shared inputs of the analysis view tests: the bundled slow-rise record (data set 12 twin), conditioned,
// and its automatic N = 10 match, computed once per test binary.

#include <string>

#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace dm::test {

inline const BlowSignals& toledoBlow() {
  static const BlowSignals blow =
      condition(RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/toledo_slow_rise.csv"));
  return blow;
}

inline ForwardModelParams tenElements() {
  ForwardModelParams p;
  p.elements = 10;
  return p;
}

inline const MatchReport& toledoAutoMatch() {
  static const MatchReport report = [] {
    MatchRequest req;
    req.method = MatchMethod::Auto;
    req.elements = 10;
    return matchBlow(toledoBlow(), req);
  }();
  return report;
}

}  // namespace dm::test

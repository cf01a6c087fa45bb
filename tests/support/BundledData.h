#pragma once
// The bundled data sets that both a unit test and its CLI end-to-end test (dm_cli_tests) walk through.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "TestHelpers.h"
#include "synth/ThesisTwins.h"

namespace dm::test {

//! The records of data/ that data/generate.sh makes from data/models/.
inline const std::vector<std::string>& bundledRecords() {
  static const std::vector<std::string> names{"f60_mixed",        "f60_mixed_us",        "steel10_toe",
                                              "hpile30_friction", "concrete20_cohesive", "toledo_slow_rise"};
  return names;
}

//! The records of data/ramps/ that have a truth file, sorted.
inline std::vector<std::filesystem::path> rampRecords() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("data/ramps"))) {
    const std::filesystem::path p = e.path();
    if (p.extension() == ".csv" && std::filesystem::exists(std::filesystem::path(p).replace_extension(".truth.json")))
      out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

//! The 21 thesis twins' specifications (data/thesis tables, data/twins/shear_split.csv).
inline std::vector<TwinSpec> bundledTwinSpecs() {
  return ThesisTwins::readSpecs(sourcePath("data/thesis"), sourcePath("data/twins/shear_split.csv"));
}

//! File stem of a twin's data set: "set03", "set12".
inline std::string twinStem(const std::string& dataSet) {
  return dataSet.size() < 2 ? "set0" + dataSet : "set" + dataSet;
}

}  // namespace dm::test

#pragma once
//! \file SitePileSummary.h
//! A pile as listed (no pile model read): name, hammer, required capacity, how many events and blows.

#include <cstdint>
#include <optional>
#include <string>

namespace dm {

struct SitePileSummary {
  std::int64_t id = 0;
  std::string name;
  std::string hammer;
  std::optional<double> requiredCapacity_N;
  std::int64_t eventCount = 0;
  std::int64_t blowCount = 0;
};

}  // namespace dm

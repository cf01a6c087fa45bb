#pragma once
//! \file DemoSite.h
//! The demonstration site (data/site): seeded piles with driving logs, end-of-drive and restrike blows made by
//! the record generator (core/synth), and the truth of each blow.
//!
//! Each pile (alternately precast concrete and steel pipe, 16-28 m below the gauges, a drop hammer sized to
//! the pile as in the recovery set) is driven to 1 m below its length (the gauges stand 1 m above grade). Its
//! driving log has 0.25 m increments from grade with a blow count growing with depth, c_final (d / D)^1.5 plus
//! a draw of +-1, at least 1 (c_final drawn in 8..20). The end-of-drive blows are the log's blows at 40, 60,
//! 80 and 100 % of its blows (the last one is the final blow); each blow's soil acts over its embedded depth
//! e = depth of the blow by the driving-log rule (DrivingLog.h): the shaft resistance grows as (e / D)^2 (unit
//! friction growing linearly with depth, in four bands of weight 1..4), the toe as 0.5 + 0.5 e / D. The
//! restrike, 1-10 days later, strikes the pile at its final depth with the shaft resistance of the end of
//! drive times a drawn setup factor (1.3-1.9) and the same toe. Each pile's required capacity is its true
//! restrike capacity times a draw of 0.85-1.15, so that some piles fail.
//!
//! The generator runs the lumped pile model at 100 elements (the site is matched with the characteristics
//! model: no inverse crime) and writes SI records at 10 kHz, 3 ms before impact, 8 L/c after it (the quality
//! screen recommends 6). All draws come from std::mt19937_64(seed) through a portable uniform (the same
//! numbers on every platform).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drive/DrivingLog.h"

namespace dm {

class DemoSite {
 public:
  struct Params {
    std::uint64_t seed = 19;
    int piles = 12;
    int restrikeBlows = 2;
    //! Throws std::invalid_argument for piles outside 1..100 or restrikeBlows outside 1..10.
    void validate() const;
  };
  //! One generated blow: its number in the event and the generator model JSON (SynthModel::fromJson).
  struct Blow {
    int number = 0;
    double depth_m = 0.0;  //!< embedded depth of the toe (the driving-log rule at the end of drive)
    nlohmann::json model;
  };
  struct Pile {
    std::string name;
    double requiredCapacity_N = 0.0;
    std::string hammer;
    std::string eodDate;
    std::string restrikeDate;
    DrivingLog log;
    std::vector<Blow> eod;
    std::vector<Blow> restrike;
    double setupFactor = 1.0;  //!< true shaft setup factor of the restrike
  };

  //! Fractions of the log's blows at which the end-of-drive blows are struck.
  static constexpr std::array<double, 4> kEodFractions{0.4, 0.6, 0.8, 1.0};

  //! Throws std::invalid_argument for invalid \p params.
  explicit DemoSite(const Params& params);
  [[nodiscard]] const std::vector<Pile>& piles() const { return m_piles; }
  //! The driving log as the CSV DrivingLogReader reads (depth_m, blows_per_0.25m, stroke_m).
  [[nodiscard]] static std::string drivingLogCsv(const DrivingLog& log);
  //! The truth of every pile and blow (capacity, shaft, toe, quakes, dampings as generated), for truth.json.
  [[nodiscard]] nlohmann::json truth() const;

 private:
  Params m_params;
  std::vector<Pile> m_piles;
};

}  // namespace dm

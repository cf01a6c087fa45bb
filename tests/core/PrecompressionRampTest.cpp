// Impact and S_p on precompression ramps (issue #15, part 4b): on every record of data/ramps/ (ramps of
// four shapes and several lengths, noise 0.3-0.6 % of FMX, soft cushions, SI and US files) the automatic
// impact is within 0.1 ms of the truth and S_p within 2 % or 2 kN, whichever is larger; and data/ramps/
// is what its generate.sh makes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "BundledData.h"
#include "TestHelpers.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

using dm::test::rampRecords;  // the records of data/ramps with a truth file beside them, sorted

}  // namespace

TEST(PrecompressionRamps, ImpactWithinATenthOfAMillisecondAndSpWithinTwoPercentOrTwoKilonewtons) {
  const auto files = rampRecords();
  ASSERT_GE(files.size(), 8u);
  std::set<std::string> shapes;
  int us = 0;
  int slowRise = 0;
  std::printf("%-26s %-11s %6s %6s %5s %8s %8s %8s %7s %6s\n", "record", "shape", "ramp", "pre", "noise", "impact",
              "S_p true", "S_p", "error", "limit");
  std::printf("%-26s %-11s %6s %6s %5s %8s %8s %8s %7s %6s\n", "", "", "ms", "ms", "%FMX", "err ms", "kN", "kN", "%",
              "%");
  double worstImpact = 0.0;
  double worstSp = 0.0;  // as a fraction of the limit
  for (const auto& f : files) {
    const json truth = readJson(fs::path(f).replace_extension(".truth.json"));
    const json& model = truth.at("model");
    const dm::Record rec = dm::RecordReader().readFile(f.string());
    const dm::BlowSignals b = dm::condition(rec);
    const double impact = truth.at("impact_time_s").get<double>();
    const double sp = truth.at("precompression_N").get<double>();
    const std::string shape = model.at("precompression").value("shape", std::string("cycloidal"));
    shapes.insert(shape);
    if (truth.at("units") == "us") ++us;
    // A soft cushion: the force above S_p takes 1.2 ms or more from impact to half its peak (about twice
    // as long as behind a stiff cushion stack).
    int half = b.impactIndex();
    while (half < b.size() - 1 && b.force(half) < 0.5 * b.force.maxCoeff()) ++half;
    if (rec.time_s(half) - impact >= 1.2e-3) ++slowRise;
    const double noise = model.at("record").at("force_noise").get<double>();
    EXPECT_GE(noise, 0.003) << f;
    EXPECT_LE(noise, 0.006) << f;

    const double errImpact = b.impactTime_s - impact;
    const double errSp = b.precompression_N - sp;
    const double limit = std::max(0.02 * sp, 2.0e3);
    worstImpact = std::max(worstImpact, std::fabs(errImpact));
    worstSp = std::max(worstSp, std::fabs(errSp) / limit);
    std::printf("%-26s %-11s %6.0f %6.1f %5.1f %+8.3f %8.1f %8.1f %+7.2f %6.2f\n", f.stem().string().c_str(),
                shape.c_str(), truth.at("precompression_ramp_s").get<double>() * 1e3,
                model.at("record").at("pre_impact_ms").get<double>(), noise * 100.0, errImpact * 1e3, sp / 1e3,
                b.precompression_N / 1e3, 100.0 * errSp / sp, 100.0 * limit / sp);
    EXPECT_LE(std::fabs(errImpact), 0.1e-3) << f;
    EXPECT_LE(std::fabs(errSp), limit) << f << ": S_p " << b.precompression_N << " N, true " << sp << " N";
  }
  std::printf("worst impact error %.3f ms, worst S_p error %.2f of its limit\n", worstImpact * 1e3, worstSp);
  // The set spans the four shapes, SI and US files and soft cushions.
  EXPECT_EQ(shapes, (std::set<std::string>{"compression", "cycloidal", "exponential", "linear"}));
  EXPECT_GE(us, 2);
  EXPECT_LT(us, static_cast<int>(files.size()));
  EXPECT_GE(slowRise, 2);
}

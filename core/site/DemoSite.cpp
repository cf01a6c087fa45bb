#include "site/DemoSite.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

namespace dm {

namespace {

// Portable uniform deviates in [lo, hi) (std::uniform_real_distribution differs between libraries).
class DemoDraw {
 public:
  explicit DemoDraw(std::uint64_t seed) : m_rng(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(m_rng() >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::mt19937_64 m_rng;
};

constexpr double kStickup_m = 1.0;  // gauges above grade
constexpr double kIncrement_m = 0.25;
constexpr int kSoilBands = 4;

std::string demoDate(int dayOfMay) {
  // All events fall in May and June 2026: day 1 is 2026-05-01.
  const int month = dayOfMay <= 31 ? 5 : 6;
  const int day = dayOfMay <= 31 ? dayOfMay : dayOfMay - 31;
  std::array<char, 48> buf{};
  std::snprintf(buf.data(), buf.size(), "2026-%02d-%02d", month, day);
  return buf.data();
}

}  // namespace

void DemoSite::Params::validate() const {
  if (piles < 1 || piles > 100) throw std::invalid_argument("demo site: piles must be in 1..100");
  if (restrikeBlows < 1 || restrikeBlows > 10)
    throw std::invalid_argument("demo site: restrike blows must be in 1..10");
}

DemoSite::DemoSite(const Params& params) : m_params(params) {
  params.validate();
  DemoDraw d(params.seed);
  for (int i = 0; i < params.piles; ++i) {
    Pile p;
    p.name = "P" + std::to_string(i + 1);
    const bool concrete = i % 2 == 0;
    const double length = d.uniform(16.0, 28.0);
    double modulus = 2.1e11, density = 7850.0, area = d.uniform(0.008, 0.012);
    if (concrete) {
      const double side = d.uniform(0.30, 0.40);
      modulus = 3.5e10;
      density = 2450.0;
      area = side * side;
    }
    const double impedance = modulus * area / std::sqrt(modulus / density);
    const double ram = d.uniform(2500.0, 6000.0) * (concrete ? 1.5 : 1.0);
    const double height = d.uniform(0.4, 0.7);
    const double cushion = d.uniform(1.0e9, 3.0e9) * (concrete ? 1.5 : 1.0);
    const double helmet = d.uniform(400.0, 1000.0);
    std::array<char, 64> hammer{};
    std::snprintf(hammer.data(), hammer.size(), "%.0f kg drop hammer, %.2f m", ram, height);
    p.hammer = hammer.data();
    // A test blow near the incident force (RecoverySet.cpp): the restrike's total stays below Z v_max.
    const double vMax = 0.6 * std::sqrt(2.0 * 9.81 * height);
    const double eodTotal = d.uniform(0.40, 0.60) * impedance * vMax;
    const double toeShare = d.uniform(0.25, 0.55);
    const double shaftFinal = (1.0 - toeShare) * eodTotal;
    const double toeFinal = toeShare * eodTotal;
    p.setupFactor = d.uniform(1.3, 1.9);
    const double skinQuake = d.uniform(1.5e-3, 3.0e-3), toeQuake = d.uniform(2.0e-3, 3.0e-3);
    const double skinZ = d.uniform(0.10, 0.30), toeZ = d.uniform(0.20, 0.50);

    // Driving log from grade to D = L - stickup, in whole increments.
    const double finalDepth = std::floor((length - kStickup_m) / kIncrement_m) * kIncrement_m;
    const double cFinal = d.uniform(8.0, 20.0);
    std::vector<DrivingLogRow> rows;
    const double stroke = height;
    for (double top = 0.0; top < finalDepth - 1e-9; top += kIncrement_m) {
      const double bottom = top + kIncrement_m;
      const double c = std::max(1.0, std::round(cFinal * std::pow(bottom / finalDepth, 1.5) + d.uniform(-1.0, 1.0)));
      rows.push_back({top, bottom, c, stroke});
    }
    p.log = DrivingLog(std::move(rows));
    const int total = static_cast<int>(std::lround(p.log.totalBlows()));

    const int eodDay = 1 + 2 * i;
    p.eodDate = demoDate(eodDay);
    p.restrikeDate = demoDate(eodDay + 1 + static_cast<int>(d.uniform(0.0, 10.0)));

    auto model = [&](const std::string& blow, std::uint64_t seed, double embedded, double shaft, double toe) {
      const double top = length - embedded;  // below the gauges
      nlohmann::json layers = nlohmann::json::array();
      for (int b = 0; b < kSoilBands; ++b)
        layers.push_back({{"from_m", top + embedded * b / kSoilBands},
                          {"to_m", top + embedded * (b + 1) / kSoilBands},
                          {"weight", b + 1.0}});
      nlohmann::json m;
      m["name"] = "demo site " + p.name + (concrete ? " (precast concrete)" : " (steel pipe)");
      m["blow"] = blow;
      m["seed"] = seed;
      m["units"] = "si";
      m["pile_model"] = "lumped";
      m["pile"] = {{"segments",
                    {{{"length_m", length}, {"area_m2", area}, {"modulus_Pa", modulus}, {"density_kgpm3", density}}}},
                   {"elements", 100}};
      m["hammer"] = {{"name", p.hammer},
                     {"ram_mass_kg", ram},
                     {"drop_height_m", height},
                     {"cushion", {{"stiffness_Npm", cushion}, {"restitution", 0.8}}},
                     {"helmet_mass_kg", helmet}};
      m["soil"] = {{"shaft",
                    {{"ultimate_N", shaft},
                     {"shape", "list"},
                     {"layers", layers},
                     {"quake_m", skinQuake},
                     {"damping_Z", skinZ}}},
                   {"toe", {{"ultimate_N", toe}, {"quake_m", toeQuake}, {"damping_Z", toeZ}}}};
      m["record"] = {{"sampling_Hz", 10000}, {"pre_impact_ms", 3.0}, {"duration_Lc", 8.0}};
      m["effects"] = nlohmann::json::array();
      return m;
    };
    const std::uint64_t seedBase = params.seed * 1000 + static_cast<std::uint64_t>(i) * 20;
    for (std::size_t k = 0; k < kEodFractions.size(); ++k) {
      const int number = std::max(1, static_cast<int>(std::ceil(kEodFractions[k] * total - 1e-9)));
      const double e = *p.log.depthOfBlow_m(number);
      const double r = e / finalDepth;
      p.eod.push_back(
          {number, e, model(std::to_string(number), seedBase + k, e, shaftFinal * r * r, toeFinal * (0.5 + 0.5 * r))});
    }
    for (int k = 0; k < params.restrikeBlows; ++k)
      p.restrike.push_back({k + 1, finalDepth,
                            model(std::to_string(k + 1), seedBase + 10 + static_cast<std::uint64_t>(k), finalDepth,
                                  shaftFinal * p.setupFactor, toeFinal)});
    p.requiredCapacity_N = std::round((shaftFinal * p.setupFactor + toeFinal) * d.uniform(0.85, 1.15) / 1e3) * 1e3;
    m_piles.push_back(std::move(p));
  }
}

std::string DemoSite::drivingLogCsv(const DrivingLog& log) {
  std::ostringstream out;
  out << "# driving log (DeltaMatch demonstration site)\ndepth_m,blows_per_0.25m,stroke_m\n";
  for (const DrivingLogRow& r : log.rows()) {
    std::array<char, 96> buf{};
    std::snprintf(buf.data(), buf.size(), "%.2f,%.0f,%.3f\n", r.depth_m, r.blowsPer025m, r.stroke_m.value_or(0.0));
    out << buf.data();
  }
  return out.str();
}

nlohmann::json DemoSite::truth() const {
  nlohmann::json piles = nlohmann::json::array();
  for (const Pile& p : m_piles) {
    auto blows = [](const std::vector<Blow>& list) {
      nlohmann::json out = nlohmann::json::array();
      for (const Blow& b : list) {
        const nlohmann::json& soil = b.model.at("soil");
        const double shaft = soil.at("shaft").at("ultimate_N").get<double>();
        const double toe = soil.at("toe").at("ultimate_N").get<double>();
        out.push_back({{"blow", b.number},
                       {"depth_m", b.depth_m},
                       {"capacity_N", shaft + toe},
                       {"shaft_N", shaft},
                       {"toe_N", toe},
                       {"model", b.model}});
      }
      return out;
    };
    piles.push_back({{"pile", p.name},
                     {"required_capacity_N", p.requiredCapacity_N},
                     {"hammer", p.hammer},
                     {"final_depth_m", p.log.finalDepth_m()},
                     {"log_blows", p.log.totalBlows()},
                     {"shaft_setup_factor", p.setupFactor},
                     {"eod", {{"date", p.eodDate}, {"blows", blows(p.eod)}}},
                     {"restrike", {{"date", p.restrikeDate}, {"blows", blows(p.restrike)}}}});
  }
  return {{"generator", "deltamatch-cli site demo"}, {"seed", m_params.seed}, {"piles", piles}};
}

}  // namespace dm

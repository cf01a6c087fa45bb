#include "synth/RecoverySet.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace dm {

void RecoverySetParams::validate() const {
  if (count < 1 || count > 1000) throw std::invalid_argument("recovery set: count must be in [1, 1000]");
  if (elements < 60 || elements > 1000) throw std::invalid_argument("recovery set: elements must be in [60, 1000]");
}

namespace {

// Portable uniform deviates in [lo, hi) (std::uniform_real_distribution differs between libraries).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : m_rng(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(m_rng() >> 11) * (1.0 / 9007199254740992.0);
  }
  int pick(int n) { return std::min(n - 1, static_cast<int>(uniform(0.0, n))); }

 private:
  std::mt19937_64 m_rng;
};

nlohmann::json segment(double length_m, double area_m2, double modulus_Pa, double density) {
  return {{"length_m", length_m}, {"area_m2", area_m2}, {"modulus_Pa", modulus_Pa}, {"density_kgpm3", density}};
}

}  // namespace

std::vector<nlohmann::json> recoverySetModels(const RecoverySetParams& params) {
  params.validate();
  Draw d(params.seed);
  std::vector<nlohmann::json> out;
  const char* kinds[] = {"steel pipe", "H-pile", "concrete", "steel over concrete"};
  for (int i = 0; i < params.count; ++i) {
    const int kind = i % 4;  // every kind equally often
    nlohmann::json segs = nlohmann::json::array();
    double impedance = 0.0;  // EA/c at the top
    double length = 0.0;
    if (kind == 0 || kind == 1) {
      length = d.uniform(10.0, 40.0);
      const double area = kind == 0 ? d.uniform(0.008, 0.020) : d.uniform(0.010, 0.018);
      segs.push_back(segment(length, area, 2.1e11, 7850.0));
      impedance = 2.1e11 * area / std::sqrt(2.1e11 / 7850.0);
    } else if (kind == 2) {
      length = d.uniform(10.0, 30.0);
      const double side = d.uniform(0.30, 0.45);
      const double E = d.uniform(3.0e10, 4.0e10);
      segs.push_back(segment(length, side * side, E, 2450.0));
      impedance = E * side * side / std::sqrt(E / 2450.0);
    } else {
      // A steel extension on a concrete pile: two wave speeds and an impedance change in one pile.
      const double steelL = d.uniform(3.0, 8.0);
      const double concreteL = d.uniform(10.0, 22.0);
      length = steelL + concreteL;
      const double side = d.uniform(0.30, 0.40);
      const double E = 3.5e10;
      const double concreteZ = E * side * side / std::sqrt(E / 2450.0);
      const double steelArea = d.uniform(0.7, 1.0) * concreteZ / (2.1e11 / std::sqrt(2.1e11 / 7850.0));
      segs.push_back(segment(steelL, steelArea, 2.1e11, 7850.0));
      segs.push_back(segment(concreteL, side * side, E, 2450.0));
      impedance = 2.1e11 * steelArea / std::sqrt(2.1e11 / 7850.0);
    }
    // Drop hammer sized to the pile: peak top velocity about v0 Z_c / (Z_c + Z) for a stiff cushion.
    const double ram = d.uniform(2500.0, 8000.0) * (kind >= 2 ? 1.5 : 1.0);
    const double height = d.uniform(0.3, 0.7);
    const double v0 = std::sqrt(2.0 * 9.81 * height);
    const double cushion = d.uniform(1.0e9, 3.0e9) * (kind >= 2 ? 1.5 : 1.0);
    // A test blow, not easy driving: a capacity near the incident force Z v_max, so that the set per blow
    // stays in the usual range of a few millimetres to about 15 mm (over-driven blows with sets of 30-45 mm
    // end the matching window while the pile is still moving).
    const double vMax = 0.6 * v0;
    const double total = d.uniform(0.6, 1.1) * impedance * vMax;
    const double toeShare = d.uniform(0.10, 0.80);
    const bool triangular = d.uniform(0.0, 1.0) < 0.5;
    // Quakes inside the matcher's bound (0.12 in, the thesis's; ParameterizationOptions::quakeCap_m): the
    // study measures the pile model's error, not that bound.
    const double skinQuake = d.uniform(1.0e-3, 3.0e-3);
    const double toeQuake = d.uniform(1.5e-3, 3.0e-3);
    const double skinZ = d.uniform(0.05, 0.40);
    const double toeZ = d.uniform(0.10, 0.50);
    const double sp = d.uniform(0.0, 1.0) < 0.5 ? 0.0 : d.uniform(0.02, 0.06) * total;
    const bool us = i % 3 == 2;
    nlohmann::json m;
    m["name"] = std::string("recovery ") + std::to_string(i + 1) + ": " + kinds[kind];
    m["blow"] = "RS-" + std::to_string(i + 1);
    m["seed"] = params.seed * 1000 + static_cast<std::uint64_t>(i);
    m["units"] = us ? "us" : "si";
    m["pile_model"] = toString(params.pileModel);
    m["pile"] = {{"segments", segs}, {"elements", params.elements}};
    m["hammer"] = {{"name", "drop hammer"},
                   {"ram_mass_kg", ram},
                   {"drop_height_m", height},
                   {"cushion", {{"stiffness_Npm", cushion}, {"restitution", 0.8}}},
                   {"helmet_mass_kg", d.uniform(400.0, 1200.0)}};
    m["precompression"] = {{"force_N", sp}, {"ramp_Lc", 10.0}};
    m["soil"] = {{"shaft",
                  {{"ultimate_N", (1.0 - toeShare) * total},
                   {"shape", triangular ? "triangular" : "uniform"},
                   {"quake_m", skinQuake},
                   {"damping_Z", skinZ}}},
                 {"toe", {{"ultimate_N", toeShare * total}, {"quake_m", toeQuake}, {"damping_Z", toeZ}}}};
    m["record"] = {
        {"sampling_Hz", d.uniform(0.0, 1.0) < 0.5 ? 20000 : 10000}, {"pre_impact_ms", 5.0}, {"duration_Lc", 10.0}};
    m["effects"] = nlohmann::json::array();
    (void)length;
    out.push_back(m);
  }
  return out;
}

}  // namespace dm

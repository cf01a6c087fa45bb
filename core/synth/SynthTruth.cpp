#include "synth/SynthTruth.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace dm {

nlohmann::json SynthTruth::toJson() const {
  using nlohmann::json;
  json j;
  j["generator"] = generator;
  j["seed"] = seed;
  j["model"] = model;
  j["units"] = units::toString(units);
  j["impact_time_s"] = impactTime_s;
  j["precompression_N"] = precompression_N;
  const PileSegment& top = pile.segments().front();
  json segs = json::array();
  for (const auto& s : pile.segments())
    segs.push_back({{"length_m", s.length_m},
                    {"area_m2", s.area_m2},
                    {"modulus_Pa", s.modulus_Pa},
                    {"density_kgpm3", s.density_kgpm3}});
  j["pile"] = {{"length_m", pile.length()},
               {"area_m2", top.area_m2},
               {"modulus_Pa", top.modulus_Pa},
               {"density_kgpm3", top.density_kgpm3},
               {"wave_speed_mps", top.waveSpeed()},
               {"impedance_Nspm", top.impedance()},
               {"travel_time_s", pile.travelTime()},
               {"mass_kg", pile.mass()},
               {"segments", segs}};
  if (!pile.crackZones().empty()) {  // only then, so that the truth of a sound pile keeps its bytes
    json zones = json::array();
    for (const PileCrackZone& z : pile.crackZones())
      zones.push_back({{"top_m", z.top_m}, {"bottom_m", z.bottom_m}, {"tension_ratio", z.tensionRatio}});
    j["pile"]["cracked"] = zones;
  }
  if (!pile.splices().empty()) {  // only then, so that the truth of a pile without splices keeps its bytes
    json splices = json::array();
    for (const PileSplice& s : pile.splices())
      splices.push_back({{"depth_m", s.depth_m}, {"slack_m", s.slack_m}, {"tension_limit_N", s.tensionLimit_N}});
    j["pile"]["splices"] = splices;
  }
  json entries = json::array();
  for (const auto& e : soil)
    entries.push_back({{"depth_m", e.depth_m},
                       {"ultimate_N", e.ultimate_N},
                       {"quake_m", e.quake_m},
                       {"damping_Nspm", e.damping_Nspm},
                       {"kind", e.toe ? "toe" : "skin"}});
  j["soil"] = {{"segments", entries},
               {"shaft_ultimate_N", shaftUltimate_N},
               {"toe_ultimate_N", toeUltimate_N},
               {"total_ultimate_N", totalUltimate_N},
               {"skin_damping_Nspm", skinDamping_Nspm},
               {"toe_damping_Nspm", toeDamping_Nspm}};
  j["capacity_N"] = capacity_N();
  j["dynamic_shear_N"] = dynamicShear_N();
  j["max_damping_N"] = maxDamping_N;
  j["max_top_displacement_m"] = maxTopDisplacement_m;
  j["final_top_displacement_m"] = finalTopDisplacement_m;
  j["precompression_displacement_m"] = precompressionDisplacement_m;
  j["max_top_velocity_mps"] = maxTopVelocity_mps;
  j["ram_energy_J"] = ramEnergy_J;
  j["time_step_s"] = timeStep_s;
  j["precompression_ramp_s"] = precompressionRamp_s;
  j["elements"] = elements;
  j["effects"] = effects;
  if (!faults.empty()) j["faults"] = faults;
  if (sequenceBlow > 0) {
    j["residual"] = {{"blow", sequenceBlow},
                     {"start", {{"skin_N", residualSkinStart_N}, {"toe_N", residualToeStart_N}}},
                     {"end", {{"skin_N", residualSkinEnd_N}, {"toe_N", residualToeEnd_N}}},
                     {"rest_state", restMessage}};
  }
  return j;
}

void SynthTruth::writeFile(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << toJson().dump(2) << "\n";
    if (!out) throw std::runtime_error("write failed: " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

}  // namespace dm

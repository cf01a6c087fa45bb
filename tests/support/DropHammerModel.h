#pragma once
// The generator model of the RSA tests (RsaStudy, RsaEmbedment, CliRsa): one uniform pile segment under a drop
// hammer with a cushion and a helmet, a uniform shaft and a toe (quake 2.5 mm and damping 0.3 Z on the
// shaft), a 20 kHz record of 10 L/c, no effects. The generator's characteristics pile.

#include <string>

#include <nlohmann/json.hpp>

namespace dm::test {

struct DropHammerSoil {
  double shaft_kN = 0.0;
  double toe_kN = 0.0;
  double toeQuake_mm = 2.5;
};

inline nlohmann::json dropHammerModel(const std::string& name, int seed, const nlohmann::json& segment, int elements,
                                      const DropHammerSoil& soil, double ramMass_kg, double drop_m) {
  return {{"name", name},
          {"blow", "1"},
          {"seed", seed},
          {"units", "si"},
          {"pile_model", "characteristics"},
          {"pile", {{"segments", {segment}}, {"elements", elements}}},
          {"hammer",
           {{"name", "drop hammer"},
            {"ram_mass_kg", ramMass_kg},
            {"drop_height_m", drop_m},
            {"cushion", {{"stiffness_Npm", 1.5e9}, {"restitution", 0.8}}},
            {"helmet_mass_kg", 800.0}}},
          {"soil",
           {{"shaft", {{"ultimate_kN", soil.shaft_kN}, {"shape", "uniform"}, {"quake_mm", 2.5}, {"damping_Z", 0.3}}},
            {"toe", {{"ultimate_kN", soil.toe_kN}, {"quake_mm", soil.toeQuake_mm}, {"damping_Z", 0.3}}}}},
          {"record", {{"sampling_Hz", 20000}, {"pre_impact_ms", 5.0}, {"duration_Lc", 10.0}}},
          {"effects", nlohmann::json::array()}};
}

//! The 12 m precast concrete pile (0.35 m square) of the RSA tests.
inline nlohmann::json concretePile12m() {
  return {{"length_m", 12.0}, {"area_m2", 0.1225}, {"modulus_GPa", 35.0}, {"density_kgpm3", 2450.0}};
}

}  // namespace dm::test

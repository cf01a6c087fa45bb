#include "synth/SynthModel.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace dm {

namespace {

using nlohmann::json;

//! A unit suffix and its factor to SI.
struct Unit {
  const char* suffix;
  double factor;
};

const std::initializer_list<Unit> kLength{{"m", 1.0}, {"ft", units::ft}};
const std::initializer_list<Unit> kSmallLength{{"m", 1.0}, {"mm", 1.0e-3}, {"in", units::inch}};
const std::initializer_list<Unit> kArea{{"m2", 1.0}, {"cm2", 1.0e-4}, {"in2", units::in2}};
const std::initializer_list<Unit> kModulus{{"Pa", 1.0}, {"GPa", 1.0e9}, {"psi", units::psi}, {"ksi", units::ksi}};
const std::initializer_list<Unit> kForce{{"N", 1.0}, {"kN", units::kN}, {"kip", units::kip}};
const std::initializer_list<Unit> kMassByWeight{{"kN", units::kN / units::g}, {"kip", units::kip / units::g}};
const std::initializer_list<Unit> kVelocity{{"mps", 1.0}, {"ftps", units::ft}};
const std::initializer_list<Unit> kStiffness{{"Npm", 1.0}, {"kNpmm", 1.0e6}, {"kippin", units::kip / units::inch}};
const std::initializer_list<Unit> kDamping{{"Nspm", 1.0}, {"kNspm", units::kN}, {"kipspft", units::kipPerFtPerS}};

//! A JSON object being read: remembers which keys were used so that leftovers (typos) are errors.
class Obj {
 public:
  Obj(const json& j, std::string path) : m_j(j), m_path(std::move(path)) {
    if (!m_j.is_object()) fail("expected an object");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument((m_path.empty() ? std::string("model") : m_path) + ": " + what);
  }
  [[nodiscard]] std::string at(const std::string& key) const { return m_path.empty() ? key : m_path + "." + key; }
  bool has(const std::string& key) const { return m_j.contains(key); }

  double number(const std::string& key, std::optional<double> def = std::nullopt) {
    if (!has(key)) {
      if (def) return *def;
      fail("missing \"" + key + "\"");
    }
    m_used.insert(key);
    const json& v = m_j.at(key);
    if (!v.is_number()) Obj::failAt(at(key), "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) Obj::failAt(at(key), "must be finite");
    return d;
  }
  std::string string(const std::string& key, std::optional<std::string> def = std::nullopt) {
    if (!has(key)) {
      if (def) return *def;
      fail("missing \"" + key + "\"");
    }
    m_used.insert(key);
    const json& v = m_j.at(key);
    if (!v.is_string()) Obj::failAt(at(key), "expected a string");
    return v.get<std::string>();
  }
  //! Which of base_<suffix> is present (at most one); empty when none.
  std::optional<std::pair<std::string, double>> findUnit(const std::string& base,
                                                         std::initializer_list<Unit> us) const {
    std::optional<std::pair<std::string, double>> found;
    for (const Unit& u : us) {
      const std::string key = base + "_" + u.suffix;
      if (!has(key)) continue;
      if (found) fail("give only one of \"" + found->first + "\" and \"" + key + "\"");
      found = std::make_pair(key, u.factor);
    }
    return found;
  }
  //! A quantity given as base_<unit> in one of \p us, converted to SI.
  std::optional<double> optQuantity(const std::string& base, std::initializer_list<Unit> us) {
    const auto found = findUnit(base, us);
    if (!found) return std::nullopt;
    return number(found->first) * found->second;
  }
  double quantity(const std::string& base, std::initializer_list<Unit> us, std::optional<double> def = std::nullopt) {
    if (auto v = optQuantity(base, us)) return *v;
    if (def) return *def;
    std::string keys;
    for (const Unit& u : us) keys += (keys.empty() ? "\"" : ", \"") + base + "_" + u.suffix + "\"";
    fail("missing " + base + " (one of " + keys + ")");
  }
  const json& raw(const std::string& key) {
    m_used.insert(key);
    return m_j.at(key);
  }
  Obj child(const std::string& key) { return Obj(raw(key), at(key)); }
  //! Every key must have been read.
  void finish() const {
    for (auto it = m_j.begin(); it != m_j.end(); ++it)
      if (!m_used.count(it.key())) fail("unknown key \"" + it.key() + "\"");
  }
  [[noreturn]] static void failAt(const std::string& path, const std::string& what) {
    throw std::invalid_argument(path + ": " + what);
  }

 private:
  const json& m_j;
  std::string m_path;
  std::set<std::string> m_used;
};

PileSegment parseSegment(Obj o) {
  PileSegment s;
  s.length_m = o.quantity("length", kLength);
  s.area_m2 = o.quantity("area", kArea);
  s.modulus_Pa = o.quantity("modulus", kModulus);
  const auto density = o.optQuantity("density", {{"kgpm3", 1.0}});
  const auto weight = o.optQuantity("unit_weight", {{"pcf", units::pcf}});
  const auto speed = o.optQuantity("wave_speed", kVelocity);
  const int given = (density ? 1 : 0) + (weight ? 1 : 0) + (speed ? 1 : 0);
  if (given != 1) o.fail("give exactly one of density_kgpm3, unit_weight_pcf, wave_speed_mps, wave_speed_ftps");
  if (density) s.density_kgpm3 = *density;
  if (weight) s.density_kgpm3 = *weight;
  if (speed) {
    if (*speed <= 0.0) o.fail("wave speed must be positive");
    s.density_kgpm3 = s.modulus_Pa / (*speed * *speed);  // c^2 = E / rho (A3.1)
  }
  o.finish();
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    o.fail(e.what());
  }
  return s;
}

CushionParams parseCushion(Obj o) {
  CushionParams c;
  c.stiffness_Npm = o.quantity("stiffness", kStiffness);
  c.restitution = o.number("restitution", 0.8);
  o.finish();
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    o.fail(e.what());
  }
  return c;
}

//! A mass given as mass_kg or as a weight (weight_kN, weight_kip).
std::optional<double> optMass(Obj& o, const std::string& prefix) {
  const auto mass = o.optQuantity(prefix + "_mass", {{"kg", 1.0}});
  const auto weight = o.optQuantity(prefix + "_weight", kMassByWeight);
  if (mass && weight) o.fail("give either " + prefix + "_mass_kg or " + prefix + "_weight_*, not both");
  return mass ? mass : weight;
}

HammerParams parseHammer(Obj o, std::string& hammerName) {
  HammerParams h;
  hammerName = o.string("name", std::string());
  const bool preset = o.has("preset");
  if (preset) {
    try {
      h = HammerParams::preset(o.string("preset"));
    } catch (const std::invalid_argument& e) {
      Obj::failAt(o.at("preset"), e.what());
    }
  }
  const auto ram = optMass(o, "ram");
  if (!ram && !preset) o.fail("missing ram_mass_kg, ram_weight_kN or ram_weight_kip");
  if (ram) h.ramMass_kg = *ram;
  const auto v = o.optQuantity("impact_velocity", kVelocity);
  const auto drop = o.optQuantity("drop_height", kLength);
  if (v && drop) o.fail("give either impact_velocity_* or drop_height_*, not both");
  if (v)
    h.impactVelocity_mps = *v;
  else if (drop)
    h.impactVelocity_mps = std::sqrt(2.0 * units::g * std::max(0.0, *drop));  // (B.5)
  else
    o.fail("missing impact_velocity_mps, impact_velocity_ftps, drop_height_m or drop_height_ft");
  if (o.has("cushion"))
    h.cushion = parseCushion(o.child("cushion"));
  else if (!preset)
    o.fail("missing \"cushion\"");
  h.helmetMass_kg = optMass(o, "helmet").value_or(h.helmetMass_kg);
  if (o.has("pile_cushion") && !o.raw("pile_cushion").is_null()) h.pileCushion = parseCushion(o.child("pile_cushion"));
  o.finish();
  try {
    h.validate();
  } catch (const std::invalid_argument& e) {
    o.fail(e.what());
  }
  return h;
}

void parseDamping(Obj& o, const std::string& base, double impedance, double& out) {
  const auto abs = o.optQuantity(base, kDamping);
  const auto rel = o.optQuantity(base, {{"Z", impedance}});  // J_c-like fraction of EA/c at the gauges
  if (abs && rel) o.fail("give " + base + " either absolute or as a fraction of Z, not both");
  out = abs ? *abs : rel.value_or(0.0);
}

std::vector<ShaftLayer> parseLayers(Obj& sh, const std::string& key) {
  std::vector<ShaftLayer> out;
  if (!sh.has(key)) return out;
  const json& layers = sh.raw(key);
  if (!layers.is_array() || layers.empty()) Obj::failAt(sh.at(key), "expected a non-empty array");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    Obj l(layers[i], sh.at(key) + "[" + std::to_string(i) + "]");
    ShaftLayer layer;
    layer.from_m = l.quantity("from", kLength);
    layer.to_m = l.quantity("to", kLength);
    layer.weight = l.number("weight");
    l.finish();
    out.push_back(layer);
  }
  return out;
}

SynthSoil parseSoil(Obj o, double impedance) {
  SynthSoil s;
  if (o.has("shaft")) {
    Obj sh = o.child("shaft");
    s.shaftUltimate_N = sh.quantity("ultimate", kForce, 0.0);
    s.shape = [&] {
      try {
        return parseShaftShape(sh.string("shape", std::string("uniform")));
      } catch (const std::invalid_argument& e) {
        Obj::failAt(sh.at("shape"), e.what());
      }
    }();
    s.layers = parseLayers(sh, "layers");
    if (!s.layers.empty() && s.shape != ShaftShape::List) sh.fail("\"layers\" are only used with shape \"list\"");
    s.dampingLayers = parseLayers(sh, "damping_layers");
    s.skinQuake_m = sh.quantity("quake", kSmallLength, s.skinQuake_m);
    parseDamping(sh, "damping", impedance, s.skinDamping_Nspm);
    sh.finish();
  }
  if (o.has("toe")) {
    Obj t = o.child("toe");
    s.toeUltimate_N = t.quantity("ultimate", kForce, 0.0);
    s.toeQuake_m = t.quantity("quake", kSmallLength, s.toeQuake_m);
    parseDamping(t, "damping", impedance, s.toeDamping_Nspm);
    t.finish();
  }
  o.finish();
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    o.fail(e.what());
  }
  return s;
}

std::array<double, 2> twoNumbers(Obj& o, const std::string& key, std::array<double, 2> def, double factor = 1.0) {
  if (!o.has(key)) return def;
  const json& v = o.raw(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    Obj::failAt(o.at(key), "expected an array of two numbers");
  return {v[0].get<double>() * factor, v[1].get<double>() * factor};
}

SynthRecordParams parseRecord(Obj o) {
  SynthRecordParams r;
  r.sampling_Hz = o.number("sampling_Hz", r.sampling_Hz);
  r.preImpact_s = o.number("pre_impact_ms", r.preImpact_s / units::ms) * units::ms;
  r.durationAfterImpact_Lc = o.number("duration_Lc", r.durationAfterImpact_Lc);
  r.forceGains = twoNumbers(o, "force_gains", r.forceGains);
  r.accelGains = twoNumbers(o, "accel_gains", r.accelGains);
  const bool g = o.has("accel_offsets_g");
  if (g && o.has("accel_offsets_mps2")) o.fail("give accel_offsets_mps2 or accel_offsets_g, not both");
  r.accelOffsets_mps2 =
      g ? twoNumbers(o, "accel_offsets_g", {}, units::g) : twoNumbers(o, "accel_offsets_mps2", r.accelOffsets_mps2);
  r.forceNoise = o.number("force_noise", r.forceNoise);
  r.accelNoise = o.number("accel_noise", r.accelNoise);
  o.finish();
  try {
    r.validate();
  } catch (const std::invalid_argument& e) {
    o.fail(e.what());
  }
  return r;
}

//! "cracked": [{"top_m", "bottom_m", "tension_ratio"}, ...] inside "pile", each zone checked against the pile
//! length of \p segs, its errors naming the key ("pile.cracked[0].tension_ratio: ...").
std::vector<PileCrackZone> parseCrackZones(Obj& p, const std::vector<PileSegment>& segs) {
  const json& arr = p.raw("cracked");
  if (!arr.is_array()) Obj::failAt(p.at("cracked"), "expected an array");
  const double length_m = PileModel(segs).length();
  std::vector<PileCrackZone> zones;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    Obj z(arr[i], p.at("cracked") + "[" + std::to_string(i) + "]");
    PileCrackZone zone;
    zone.top_m = z.quantity("top", kLength);
    zone.bottom_m = z.quantity("bottom", kLength);
    zone.tensionRatio = z.number("tension_ratio");
    z.finish();
    if (zone.tensionRatio <= 0.0 || zone.tensionRatio > 1.0)
      Obj::failAt(z.at("tension_ratio"),
                  "must be in (0, 1] (E in tension / E), got " + std::to_string(zone.tensionRatio));
    try {
      zone.validate(length_m);
    } catch (const std::invalid_argument& e) {
      z.fail(e.what());
    }
    zones.push_back(zone);
  }
  return zones;
}

//! "splices": [{"depth_m", "slack_mm", "tension_limit_kN"}, ...] inside "pile" (PileSplice; the site file's pile
//! JSON writes the same SI keys, depth_m, slack_m, tension_limit_N). No tension limit: 0, the joint carries no
//! tension at all (PileSplice's default). Errors name the key ("pile.splices[0].slack_mm: ...").
std::vector<PileSplice> parseSplices(Obj& p, const std::vector<PileSegment>& segs) {
  const json& arr = p.raw("splices");
  if (!arr.is_array()) Obj::failAt(p.at("splices"), "expected an array");
  const double length_m = PileModel(segs).length();
  std::vector<PileSplice> splices;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    Obj z(arr[i], p.at("splices") + "[" + std::to_string(i) + "]");
    PileSplice splice;
    splice.depth_m = z.quantity("depth", kLength);
    splice.slack_m = z.quantity("slack", kSmallLength);
    splice.tensionLimit_N = z.quantity("tension_limit", kForce, 0.0);
    z.finish();
    // A bad value is named by the key the user wrote (slack_mm, not slack) and quoted in its unit.
    const auto bad = [&z](const std::string& base, std::initializer_list<Unit> us, const std::string& rule) {
      const auto found = z.findUnit(base, us);
      if (!found) z.fail(base + " " + rule);  // not reached: the value was read from one of these keys
      Obj::failAt(z.at(found->first), rule + ", got " + std::to_string(z.number(found->first)));
    };
    if (!(splice.depth_m > 0.0 && splice.depth_m < length_m))
      bad("depth", kLength, "must lie inside the pile, 0 < depth < " + std::to_string(length_m) + " m");
    if (splice.slack_m < 0.0) bad("slack", kSmallLength, "must be >= 0");
    if (splice.tensionLimit_N < 0.0) bad("tension_limit", kForce, "must be >= 0 (0: no tension through the joint)");
    try {
      splice.validate(length_m);
    } catch (const std::invalid_argument& e) {
      z.fail(e.what());
    }
    splices.push_back(splice);
  }
  return splices;
}

}  // namespace

void SynthModel::validate() const {
  if (pile.empty()) throw std::invalid_argument("synthetic model has no pile");
  if (elements < 60 || elements > 1000)
    throw std::invalid_argument("generator elements must be in [60, 1000], got " + std::to_string(elements));
  hammer.validate();
  soil.validate();
  record.validate();
  if (!std::isfinite(precompression_N) || precompression_N < 0.0)
    throw std::invalid_argument("precompression must be finite and >= 0");
  if (precompression_N > 0.0 && precompression_N >= soil.shaftUltimate_N + soil.toeUltimate_N)
    throw std::invalid_argument(
        "precompression must be below the total soil ultimate, or the pile plunges before impact");
  if (!std::isfinite(precompressionRamp_Lc) || precompressionRamp_Lc < 1.0 || precompressionRamp_Lc > 100.0)
    throw std::invalid_argument("precompression ramp must be in [1, 100] L/c");
  if (pileModel == PileModelKind::Characteristics && !pile.crackZones().empty())
    throw std::invalid_argument(
        "pile.cracked: the characteristics pile model cannot carry a zone cracked in tension; "
        "use the lumped pile model");
}

SynthModel SynthModel::fromJson(const nlohmann::json& j) {
  Obj o(j, "");
  SynthModel m;
  m.source = j;
  m.name = o.string("name", m.name);
  m.blow = o.string("blow", m.blow);
  if (o.has("seed")) {
    const json& s = o.raw("seed");
    if (!s.is_number_unsigned() && !(s.is_number_integer() && s.get<long long>() >= 0))
      Obj::failAt("seed", "expected a non-negative integer");
    m.seed = s.get<std::uint64_t>();
  }
  try {
    m.units = units::parseSystem(o.string("units", std::string("si")));
  } catch (const std::invalid_argument& e) {
    Obj::failAt("units", e.what());
  }
  if (o.has("pile_model")) {
    try {
      m.pileModel = parsePileModelKind(o.string("pile_model", std::string("lumped")));
    } catch (const std::invalid_argument& e) {
      Obj::failAt("pile_model", e.what());
    }
  }
  if (!o.has("pile")) o.fail("missing \"pile\"");
  {
    Obj p = o.child("pile");
    std::vector<PileSegment> segs;
    if (p.has("segments")) {
      const json& arr = p.raw("segments");
      if (!arr.is_array() || arr.empty()) Obj::failAt(p.at("segments"), "expected a non-empty array");
      for (std::size_t i = 0; i < arr.size(); ++i)
        segs.push_back(parseSegment(Obj(arr[i], p.at("segments") + "[" + std::to_string(i) + "]")));
    } else {
      p.fail("missing \"segments\"");
    }
    const double n = p.number("elements", 100.0);
    if (n != std::floor(n) || n < 60.0 || n > 1000.0) Obj::failAt(p.at("elements"), "must be an integer in [60, 1000]");
    m.elements = static_cast<int>(n);
    std::vector<PileCrackZone> zones;
    if (p.has("cracked")) zones = parseCrackZones(p, segs);
    std::vector<PileSplice> splices;
    if (p.has("splices")) splices = parseSplices(p, segs);
    p.finish();
    m.pile = PileModel(std::move(segs));
    if (!splices.empty()) {
      try {
        m.pile.setSplices(std::move(splices));
      } catch (const std::invalid_argument& e) {
        Obj::failAt(p.at("splices"), e.what());
      }
    }
    if (!zones.empty()) {
      try {
        m.pile.setCrackZones(std::move(zones));
      } catch (const std::invalid_argument& e) {
        Obj::failAt(p.at("cracked"), e.what());  // overlapping zones
      }
      if (m.pileModel == PileModelKind::Characteristics)
        Obj::failAt(p.at("cracked"),
                    "the characteristics pile model cannot carry a zone cracked in tension (its "
                    "cells have one travel time for both signs of the strain); use \"pile_model\": "
                    "\"lumped\"");
    }
  }
  std::string hammerName;
  if (!o.has("hammer")) o.fail("missing \"hammer\"");
  m.hammer = parseHammer(o.child("hammer"), hammerName);
  if (o.has("precompression")) {
    Obj pc = o.child("precompression");
    m.precompression_N = pc.quantity("force", kForce, 0.0);
    m.precompressionRamp_Lc = pc.number("ramp_Lc", m.precompressionRamp_Lc);
    if (pc.has("shape")) {
      try {
        m.precompressionRampShape = parseRampShape(pc.string("shape"));
      } catch (const std::invalid_argument& e) {
        Obj::failAt(pc.at("shape"), e.what());
      }
    }
    pc.finish();
  }
  if (!o.has("soil")) o.fail("missing \"soil\"");
  m.soil = parseSoil(o.child("soil"), m.pile.impedanceAtTop());
  if (o.has("record")) m.record = parseRecord(o.child("record"));
  if (o.has("effects")) {
    const json& e = o.raw("effects");
    if (!e.is_array()) Obj::failAt("effects", "expected an array");
    for (std::size_t i = 0; i < e.size(); ++i) {
      try {
        m.effects.push_back(makeSynthEffect(e[i]));
      } catch (const std::invalid_argument& ex) {
        Obj::failAt("effects[" + std::to_string(i) + "]", ex.what());
      }
    }
  }
  if (o.has("faults")) {
    const json& f = o.raw("faults");
    if (!f.is_array()) Obj::failAt("faults", "expected an array");
    for (std::size_t i = 0; i < f.size(); ++i) {
      try {
        m.faults.push_back(makeSynthFault(f[i], m.seed, i));
      } catch (const std::invalid_argument& ex) {
        Obj::failAt("faults[" + std::to_string(i) + "]", ex.what());
      }
    }
  }
  o.finish();
  try {
    m.validate();
  } catch (const std::invalid_argument& ex) {
    o.fail(ex.what());
  }
  return m;
}

SynthModel SynthModel::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the model file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON: " + e.what());
  }
  try {
    return fromJson(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

nlohmann::json SynthModel::toJson() const {
  json j;
  j["name"] = name;
  j["blow"] = blow;
  j["seed"] = seed;
  j["units"] = units::toString(units);
  json segs = json::array();
  for (const auto& s : pile.segments())
    segs.push_back({{"length_m", s.length_m},
                    {"area_m2", s.area_m2},
                    {"modulus_Pa", s.modulus_Pa},
                    {"density_kgpm3", s.density_kgpm3}});
  j["pile"] = {{"segments", segs}, {"elements", elements}};
  if (!pile.crackZones().empty()) {  // only then, so that models without zones keep their canonical JSON
    json zones = json::array();
    for (const PileCrackZone& z : pile.crackZones())
      zones.push_back({{"top_m", z.top_m}, {"bottom_m", z.bottom_m}, {"tension_ratio", z.tensionRatio}});
    j["pile"]["cracked"] = zones;
  }
  if (!pile.splices().empty()) {  // only then, so that models without splices keep their canonical JSON
    json splices = json::array();
    for (const PileSplice& s : pile.splices())
      splices.push_back({{"depth_m", s.depth_m}, {"slack_m", s.slack_m}, {"tension_limit_N", s.tensionLimit_N}});
    j["pile"]["splices"] = splices;
  }
  j["pile_model"] = toString(pileModel);
  auto cushion = [](const CushionParams& c) {
    return json{{"stiffness_Npm", c.stiffness_Npm}, {"restitution", c.restitution}};
  };
  json h{{"ram_mass_kg", hammer.ramMass_kg},
         {"impact_velocity_mps", hammer.impactVelocity_mps},
         {"cushion", cushion(hammer.cushion)},
         {"helmet_mass_kg", hammer.helmetMass_kg}};
  if (source.is_object() && source.contains("hammer") && source["hammer"].contains("name"))
    h["name"] = source["hammer"]["name"];
  if (hammer.pileCushion) h["pile_cushion"] = cushion(*hammer.pileCushion);
  j["hammer"] = h;
  j["precompression"] = {{"force_N", precompression_N}, {"ramp_Lc", precompressionRamp_Lc}};
  // Only a shape other than the default, so that models without one keep their canonical JSON.
  if (precompressionRampShape != RampShape::Cycloidal) j["precompression"]["shape"] = toString(precompressionRampShape);
  json shaft{{"ultimate_N", soil.shaftUltimate_N},
             {"shape", toString(soil.shape)},
             {"quake_m", soil.skinQuake_m},
             {"damping_Nspm", soil.skinDamping_Nspm}};
  if (soil.shape == ShaftShape::List) {
    json layers = json::array();
    for (const auto& l : soil.layers) layers.push_back({{"from_m", l.from_m}, {"to_m", l.to_m}, {"weight", l.weight}});
    shaft["layers"] = layers;
  }
  if (!soil.dampingLayers.empty()) {
    json layers = json::array();
    for (const auto& l : soil.dampingLayers)
      layers.push_back({{"from_m", l.from_m}, {"to_m", l.to_m}, {"weight", l.weight}});
    shaft["damping_layers"] = layers;
  }
  j["soil"] = {
      {"shaft", shaft},
      {"toe",
       {{"ultimate_N", soil.toeUltimate_N}, {"quake_m", soil.toeQuake_m}, {"damping_Nspm", soil.toeDamping_Nspm}}}};
  j["record"] = {{"sampling_Hz", record.sampling_Hz},
                 {"pre_impact_ms", record.preImpact_s / units::ms},
                 {"duration_Lc", record.durationAfterImpact_Lc},
                 {"force_gains", record.forceGains},
                 {"accel_gains", record.accelGains},
                 {"accel_offsets_mps2", record.accelOffsets_mps2},
                 {"force_noise", record.forceNoise},
                 {"accel_noise", record.accelNoise}};
  json effs = json::array();
  for (const auto& e : effects) effs.push_back(e->toJson());
  j["effects"] = effs;
  if (!faults.empty()) {  // only when there are faults, so fault-free models keep their canonical JSON
    json fs = json::array();
    for (const auto& f : faults) fs.push_back(f->toJson()["spec"]);
    j["faults"] = fs;
  }
  return j;
}

}  // namespace dm

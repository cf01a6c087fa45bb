#include "record/CsvImportSpecJson.h"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

#include "record/CsvAutodetection.h"
#include "record/RecordError.h"
#include "units/Units.h"

namespace dm {

namespace {

using nlohmann::json;

const std::map<std::string, ColumnRole>& roles() {
  static const std::map<std::string, ColumnRole> r = {{"ignore", ColumnRole::Ignore},
                                                      {"time", ColumnRole::Time},
                                                      {"force", ColumnRole::Force},
                                                      {"acceleration", ColumnRole::Acceleration},
                                                      {"velocity", ColumnRole::Velocity}};
  return r;
}

class SpecParser {
 public:
  explicit SpecParser(std::string source) : m_source(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const { throw RecordError(m_source, 0, what); }

  void allowOnly(const json& o, const std::string& where, std::initializer_list<const char*> keys) const {
    for (auto it = o.begin(); it != o.end(); ++it) {
      bool known = false;
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) fail(where + "unknown key \"" + it.key() + "\"");
    }
  }

  std::optional<double> number(const json& o, const char* key, const std::string& where) const {
    if (!o.contains(key) || o[key].is_null()) return std::nullopt;
    if (!o[key].is_number() || !std::isfinite(o[key].get<double>())) fail(where + key + ": expected a number");
    return o[key].get<double>();
  }

  //! Exactly one of the spellings (SI factor each) must be given.
  double quantity(const json& o, const std::string& where, std::initializer_list<std::pair<const char*, double>> keys) {
    std::optional<double> value;
    std::string names;
    for (const auto& [k, factor] : keys) {
      names += (names.empty() ? "" : " | ") + std::string(k);
      if (const auto v = number(o, k, where)) {
        if (value) fail(where + "give one of " + names + ", not several");
        value = *v * factor;
      }
    }
    if (!value) fail(where + "missing " + names);
    return *value;
  }

  char character(const json& o, const char* key, char def) const {
    if (!o.contains(key)) return def;
    if (!o[key].is_string() || o[key].get<std::string>().size() != 1)
      fail(std::string(key) + ": expected one character");
    return o[key].get<std::string>()[0];
  }

 private:
  std::string m_source;
};

}  // namespace

CsvImportSpec importSpecFromJson(const json& j, const std::string& sourceName) {
  SpecParser p(sourceName);
  if (!j.is_object()) p.fail("an import mapping is a JSON object");
  p.allowOnly(j, "",
              {"delimiter", "decimal", "skip_lines", "header", "columns", "sampling_Hz", "pile", "name", "blow"});
  CsvImportSpec s;
  s.delimiter = p.character(j, "delimiter", ',');
  s.decimalSeparator = p.character(j, "decimal", '.');
  if (j.contains("skip_lines")) {
    if (!j["skip_lines"].is_number_integer() || j["skip_lines"].get<int>() < 0)
      p.fail("skip_lines: expected an integer >= 0");
    s.skipLines = j["skip_lines"].get<int>();
  }
  if (j.contains("header")) {
    if (!j["header"].is_boolean()) p.fail("header: expected true or false");
    s.hasHeaderRow = j["header"].get<bool>();
  }
  if (!j.contains("columns") || !j["columns"].is_array()) p.fail("columns: expected an array");
  for (std::size_t i = 0; i < j["columns"].size(); ++i) {
    const json& c = j["columns"][i];
    const std::string where = "columns[" + std::to_string(i) + "]: ";
    if (!c.is_object()) p.fail(where + "expected an object");
    p.allowOnly(c, where, {"column", "role", "unit", "scale"});
    ColumnMapping m;
    if (!c.contains("column") || !c["column"].is_number_integer() || c["column"].get<int>() < 0)
      p.fail(where + "column: expected a 0-based index");
    m.column = c["column"].get<int>();
    if (!c.contains("role") || !c["role"].is_string() || roles().count(c["role"].get<std::string>()) == 0)
      p.fail(where + "role: expected ignore, time, force, acceleration or velocity");
    m.role = roles().at(c["role"].get<std::string>());
    if (c.contains("unit")) {
      if (!c["unit"].is_string()) p.fail(where + "unit: expected a string");
      m.unit = c["unit"].get<std::string>();
    }
    m.scale = p.number(c, "scale", where).value_or(1.0);
    s.columns.push_back(m);
  }
  s.samplingRate_Hz = p.number(j, "sampling_Hz", "");
  if (!j.contains("pile") || !j["pile"].is_object()) p.fail("pile: expected an object");
  const json& pile = j["pile"];
  // One uniform pile, or "segments": [{the same keys}, ...] top first for a spliced or non-uniform pile.
  const auto segment = [&p](const json& o, const std::string& where) {
    p.allowOnly(o, where,
                {"length_m", "length_ft", "area_m2", "area_in2", "modulus_Pa", "modulus_ksi", "density_kgpm3",
                 "wave_speed_mps", "wave_speed_ftps"});
    const double length = p.quantity(o, where, {{"length_m", 1.0}, {"length_ft", units::ft}});
    const double area = p.quantity(o, where, {{"area_m2", 1.0}, {"area_in2", units::in2}});
    const double modulus = p.quantity(o, where, {{"modulus_Pa", 1.0}, {"modulus_ksi", units::ksi}});
    double density = 0.0;
    if (o.contains("density_kgpm3")) {
      density = p.quantity(o, where, {{"density_kgpm3", 1.0}});
    } else {
      const double c = p.quantity(o, where, {{"wave_speed_mps", 1.0}, {"wave_speed_ftps", units::ft}});
      if (!(c > 0.0)) p.fail(where + "the wave speed must be > 0");
      density = modulus / (c * c);
    }
    return PileSegment{length, area, modulus, density};
  };
  std::vector<PileSegment> segments;
  if (pile.contains("segments")) {
    p.allowOnly(pile, "pile: ", {"segments"});
    if (!pile["segments"].is_array() || pile["segments"].empty()) p.fail("pile: segments: expected a non-empty array");
    for (std::size_t i = 0; i < pile["segments"].size(); ++i) {
      const std::string where = "pile: segments[" + std::to_string(i) + "]: ";
      if (!pile["segments"][i].is_object()) p.fail(where + "expected an object");
      segments.push_back(segment(pile["segments"][i], where));
    }
  } else {
    segments.push_back(segment(pile, "pile: "));
  }
  try {
    s.pile = PileModel(std::move(segments));
  } catch (const std::invalid_argument& e) {
    p.fail(std::string("pile: ") + e.what());
  }
  if (j.contains("name") && j["name"].is_string()) s.name = j["name"].get<std::string>();
  if (j.contains("blow") && j["blow"].is_string()) s.blow = j["blow"].get<std::string>();
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    p.fail(e.what());
  }
  return s;
}

namespace {

json readJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open the import mapping");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw RecordError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

CsvImportSpec readImportSpec(const std::string& path) { return importSpecFromJson(readJson(path), path); }

CsvImportSpec readImportSpec(const std::string& path, const std::string& dataFile, std::vector<std::string>* notes) {
  json j = readJson(path);
  if (j.is_object() && !j.contains("columns")) {
    const CsvAutodetection found = autodetectCsv(dataFile);
    if (found.spec.columns.empty()) {
      std::string why;
      for (const std::string& n : found.notes) why += (why.empty() ? "" : "; ") + n;
      throw RecordError(dataFile, 0, "no column roles detected (" + why + "): give \"columns\" in " + path);
    }
    const json detected = importSpecToJson(found.spec);
    for (const char* key : {"delimiter", "decimal", "skip_lines", "header", "columns"})
      if (!j.contains(key)) j[key] = detected[key];
    if (notes != nullptr) *notes = found.notes;
  }
  return importSpecFromJson(j, path);
}

json importSpecToJson(const CsvImportSpec& spec) {
  static const std::map<ColumnRole, const char*> names = {{ColumnRole::Ignore, "ignore"},
                                                          {ColumnRole::Time, "time"},
                                                          {ColumnRole::Force, "force"},
                                                          {ColumnRole::Acceleration, "acceleration"},
                                                          {ColumnRole::Velocity, "velocity"}};
  json cols = json::array();
  for (const ColumnMapping& c : spec.columns)
    cols.push_back({{"column", c.column}, {"role", names.at(c.role)}, {"unit", c.unit}, {"scale", c.scale}});
  const auto segment = [](const PileSegment& seg) {
    return json{{"length_m", seg.length_m},
                {"area_m2", seg.area_m2},
                {"modulus_Pa", seg.modulus_Pa},
                {"density_kgpm3", seg.density_kgpm3}};
  };
  json pile = json::object();
  if (spec.pile.segments().size() == 1) {
    pile = segment(spec.pile.segments().front());
  } else {
    pile["segments"] = json::array();
    for (const PileSegment& seg : spec.pile.segments()) pile["segments"].push_back(segment(seg));
  }
  json j{{"delimiter", std::string(1, spec.delimiter)},
         {"decimal", std::string(1, spec.decimalSeparator)},
         {"skip_lines", spec.skipLines},
         {"header", spec.hasHeaderRow},
         {"columns", cols},
         {"sampling_Hz", spec.samplingRate_Hz ? json(*spec.samplingRate_Hz) : json(nullptr)},
         {"pile", pile},
         {"name", spec.name},
         {"blow", spec.blow}};
  return j;
}

}  // namespace dm

#include "project/ProjectFile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/AtomicFile.h"
#include "record/ConditioningJson.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "record/RecordWriter.h"

namespace dm {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "deltamatch-project";

//! Reads one project's JSON with the file name for messages; semantic errors name the JSON location.
class Parser {
 public:
  Parser(std::string source, std::string folder, bool embeddedOnly = false)
      : m_source(std::move(source)), m_folder(std::move(folder)), m_embeddedOnly(embeddedOnly) {}

  Project parse(const std::string& text) {
    try {
      return parseJson(text);
    } catch (const json::exception& e) {
      // Values that are valid JSON but not representable (1e400, integers beyond 64 bits).
      fail(0, std::string("invalid JSON value: ") + e.what());
    }
  }

 private:
  Project parseJson(const std::string& text) {
    if (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0)
      fail(1, "the file is UTF-16, not UTF-8 text: save it as UTF-8");
    if (text.size() > ProjectFile::kMaxBytes)
      fail(0, "the file is larger than " + std::to_string(ProjectFile::kMaxBytes >> 20) + " MB");
    json j;
    int depth = 0;
    try {
      j = json::parse(text, [&](int, json::parse_event_t event, json&) {
        if (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) {
          if (++depth > ProjectFile::kMaxDepth)
            fail(0, "JSON nested deeper than " + std::to_string(ProjectFile::kMaxDepth) + " levels");
        } else if (event == json::parse_event_t::object_end || event == json::parse_event_t::array_end) {
          --depth;
        }
        return true;
      });
    } catch (const json::parse_error& e) {
      const auto upto = std::min<std::size_t>(e.byte, text.size());
      const int line =
          1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
      std::string what = e.what();
      const auto lastRead = what.find("; last read");  // the echoed input can be huge
      if (lastRead != std::string::npos) what.erase(lastRead);
      fail(line, "not valid JSON: " + what);
    }
    if (!j.is_object()) fail(0, "not a DeltaMatch project (the top level is not a JSON object)");
    if (!j.contains("format") || j["format"] != kFormat)
      fail(0, "not a DeltaMatch project (\"format\" is not \"deltamatch-project\")");
    if (!j.contains("version") || !j["version"].is_number_integer()) fail(0, "\"version\": expected an integer");
    const int version = j["version"].get<int>();
    if (version > Project::kVersion)
      fail(0, "written by a newer DeltaMatch (project version " + std::to_string(version) +
                  "; this build reads up to " + std::to_string(Project::kVersion) + ")");
    if (version < 1) fail(0, "\"version\": " + std::to_string(version) + " is not a project version");
    migrate(j, version);

    Project p;
    allowOnly(j, "", {"format", "version", "name", "units", "notes", "site", "load_test", "blows", "pile_model"});
    try {
      p.pileModel = parsePileModelKind(optString(j, "pile_model", "characteristics"));
    } catch (const std::invalid_argument& e) {
      fail(0, std::string("\"pile_model\": ") + e.what());
    }
    p.name = optString(j, "name", "");
    p.notes = optString(j, "notes", "");
    if (j.contains("site") && !j["site"].is_null()) p.site = site(j["site"]);
    const std::string units = optString(j, "units", "si");
    if (units != "si" && units != "us") fail(0, "\"units\": expected \"si\" or \"us\", got \"" + units + "\"");
    p.units = units == "us" ? units::System::US : units::System::SI;
    if (j.contains("load_test") && !j["load_test"].is_null()) {
      if (!j["load_test"].is_string()) fail(0, "\"load_test\": expected a path or null");
      p.loadTestPath = resolve(j["load_test"].get<std::string>());
    }
    if (!j.contains("blows") || !j["blows"].is_array()) fail(0, "\"blows\": expected an array");
    if (j["blows"].size() > ProjectFile::kMaxBlows)
      fail(0, "more than " + std::to_string(ProjectFile::kMaxBlows) + " blows");
    for (std::size_t i = 0; i < j["blows"].size(); ++i)
      p.blows.push_back(blow(j["blows"][i], "blows[" + std::to_string(i) + "]"));
    return p;
  }

  [[noreturn]] void fail(int line, const std::string& reason) const { throw RecordError(m_source, line, reason); }

 public:
  ProjectBlow blowOf(const json& b, const std::string& where) const {
    try {
      return blow(b, where);
    } catch (const json::exception& e) {
      fail(0, where + ": invalid JSON value: " + e.what());
    }
  }

 private:
  //! Brings an older schema up to Project::kVersion, one version step at a time.
  static void migrate(json& j, int version) {
    if (!j.contains("blows") || !j["blows"].is_array()) return;  // reported by the reader
    if (version < 2)                                             // v1 -> v2: the time shift marker
      for (json& b : j["blows"])
        if (b.is_object() && b.contains("markers") && b["markers"].is_object()) b["markers"]["time_shift_s"] = 0.0;
    if (version < 3)  // v2 -> v3: solutions had only their soil; the first one becomes the preferred one
      for (json& b : j["blows"]) {
        if (!b.is_object() || !b.contains("solutions") || !b["solutions"].is_array()) continue;
        for (std::size_t k = 0; k < b["solutions"].size(); ++k) {
          json& sol = b["solutions"][k];
          if (!sol.is_object()) continue;
          sol["preferred"] = k == 0;
          sol["results"] = nullptr;
        }
      }
    if (version < 4)  // v3 -> v4: every solution so far came from the lumped-mass model
      for (json& b : j["blows"]) {
        if (!b.is_object() || !b.contains("solutions") || !b["solutions"].is_array()) continue;
        for (json& sol : b["solutions"])
          if (sol.is_object()) sol["pile_model"] = "lumped";
      }
    // v4 -> v5: the optional blow key embedment_m; a v4 blow has none (not given), nothing to add.
    // v5 -> v6: the optional solution key soil_top_m (its soil top from an embedment); a v5 solution has
    // none: matched without an embedment, as the GUI did then.
    // v6 -> v7: the optional project key site; a v6 project has none (no site data given).
    j["version"] = Project::kVersion;
  }

  void allowOnly(const json& o, const std::string& where, std::initializer_list<const char*> keys) const {
    for (auto it = o.begin(); it != o.end(); ++it)
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; }))
        fail(0, (where.empty() ? std::string() : where + ": ") + "unknown key \"" + it.key() + "\"");
  }

  std::string optString(const json& o, const char* key, const std::string& def, const std::string& where = "") const {
    if (!o.contains(key) || o[key].is_null()) return def;
    if (!o[key].is_string()) fail(0, (where.empty() ? std::string() : where + ".") + key + ": expected a string");
    return o[key].get<std::string>();
  }

  std::optional<double> optNumber(const json& o, const char* key, const std::string& where) const {
    if (!o.contains(key) || o[key].is_null()) return std::nullopt;
    if (!o[key].is_number() || !std::isfinite(o[key].get<double>()))
      fail(0, where + "." + key + ": expected a finite number or null");
    return o[key].get<double>();
  }

  //! Optional per-channel averaging switches: an array of \p channels booleans; absent or null = all on.
  std::vector<bool> optSwitches(const json& o, const char* key, std::size_t channels, const std::string& where) const {
    if (!o.contains(key) || o[key].is_null()) return {};
    const json& a = o[key];
    if (!a.is_array() || a.size() != channels)
      fail(0, where + "." + key + ": expected an array of " + std::to_string(channels) + " booleans");
    std::vector<bool> out;
    for (const json& v : a) {
      if (!v.is_boolean()) fail(0, where + "." + key + ": expected booleans");
      out.push_back(v.get<bool>());
    }
    if (std::none_of(out.begin(), out.end(), [](bool on) { return on; }))
      fail(0, where + "." + key + ": at least one channel must be averaged");
    return out;
  }

  //! Relative paths stay relative to the project folder; nothing else is interpreted.
  std::string resolve(const std::string& stored) const {
    if (stored.empty()) fail(0, "empty path");
    const fs::path p(stored);
    if (p.is_absolute()) return p.lexically_normal().string();
    return (fs::path(m_folder) / p).lexically_normal().string();
  }

  //! An array of finite numbers (>= 0 unless \p anySign).
  Eigen::VectorXd numbers(const json& o, const char* key, const std::string& where, bool anySign = false) const {
    if (!o.contains(key) || !o[key].is_array()) fail(0, where + "." + key + ": expected an array of numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(o[key].size()));
    for (std::size_t k = 0; k < o[key].size(); ++k) {
      const json& x = o[key][k];
      if (!x.is_number() || !std::isfinite(x.get<double>()) || (!anySign && x.get<double>() < 0.0))
        fail(0, where + "." + key + "[" + std::to_string(k) + "]: expected a finite number" + (anySign ? "" : " >= 0"));
      v(static_cast<Eigen::Index>(k)) = x.get<double>();
    }
    return v;
  }

  double number(const json& o, const char* key, const std::string& where) const {
    if (!o.contains(key) || !o[key].is_number() || !std::isfinite(o[key].get<double>()))
      fail(0, where + "." + key + ": expected a finite number");
    return o[key].get<double>();
  }

  std::array<double, 2> pair(const json& o, const char* key, const std::string& where) const {
    const Eigen::VectorXd v = numbers(o, key, where, true);
    if (v.size() != 2) fail(0, where + "." + key + ": expected [low, high]");
    return {v(0), v(1)};
  }

  //! The "results" object of a solution (schema 3): what the soil yields on the blow.
  void results(const json& r, const std::string& w, ProjectSolution& sol) const {
    if (!r.is_object()) fail(0, w + ": expected an object or null");
    allowOnly(r, w,
              {"precompression_N", "quality", "max_damping_N", "capacity_range_N", "toe_range_N", "shaft_range_N",
               "precompression_share_N", "iterations", "runtime_s"});
    sol.precompression_N = number(r, "precompression_N", w);
    if (!r.contains("quality") || !r["quality"].is_object()) fail(0, w + ".quality: expected an object");
    const json& q = r["quality"];
    const std::string wq = w + ".quality";
    allowOnly(q, wq, {"mq", "e1_N", "e2_N", "e3_N", "cr1_N", "cr2_N", "cr3_N", "max_force_N"});
    sol.quality.quality = number(q, "mq", wq);
    sol.quality.e1 = number(q, "e1_N", wq);
    sol.quality.e2 = number(q, "e2_N", wq);
    sol.quality.e3 = number(q, "e3_N", wq);
    sol.quality.cr1 = number(q, "cr1_N", wq);
    sol.quality.cr2 = number(q, "cr2_N", wq);
    sol.quality.cr3 = number(q, "cr3_N", wq);
    sol.quality.maxForce = number(q, "max_force_N", wq);
    sol.maxDamping_N = number(r, "max_damping_N", w);
    sol.capacityRange_N = pair(r, "capacity_range_N", w);
    sol.toeRange_N = pair(r, "toe_range_N", w);
    sol.shaftRange_N = pair(r, "shaft_range_N", w);
    sol.precompressionShare_N = numbers(r, "precompression_share_N", w, true);
    if (sol.precompressionShare_N.size() != 0 && sol.precompressionShare_N.size() != sol.soil.ultimate_N.size())
      fail(0, w + ".precompression_share_N: expected one value per element or none");
    if (!r.contains("iterations") || !r["iterations"].is_number_integer() || r["iterations"].get<long long>() < 0 ||
        r["iterations"].get<long long>() > 1000000000)
      fail(0, w + ".iterations: expected an integer >= 0");
    sol.iterations = r["iterations"].get<int>();
    sol.runtime_s = number(r, "runtime_s", w);
    sol.hasResults = true;
  }

  //! The project's "site" object (schema 7): strings only, each optional.
  SiteInfo site(const json& o) const {
    if (!o.is_object()) fail(0, "site: expected an object or null");
    allowOnly(o, "site", {"site", "pile", "test_date", "operator", "hammer", "instrument"});
    SiteInfo s;
    s.site = optString(o, "site", "", "site");
    s.pile = optString(o, "pile", "", "site");
    s.testDate = optString(o, "test_date", "", "site");
    s.operatorName = optString(o, "operator", "", "site");
    s.hammer = optString(o, "hammer", "", "site");
    s.instrument = optString(o, "instrument", "", "site");
    return s;
  }

  ProjectBlow blow(const json& b, const std::string& where) const {
    if (!b.is_object()) fail(0, where + ": expected an object");
    allowOnly(b, where, {"record", "embedded_record", "markers", "notes", "solutions", "conditioning", "embedment_m"});
    ProjectBlow out;
    if (!b.contains("record") || !b["record"].is_string()) fail(0, where + ".record: expected a path");
    out.recordPath = resolve(b["record"].get<std::string>());
    const std::string embedded = optString(b, "embedded_record", "", where);
    std::error_code ec;
    if (m_embeddedOnly) {  // the copy is the record (the site database): the path is provenance only
      if (embedded.empty()) fail(0, where + ".embedded_record: missing");
      std::istringstream in(embedded);
      out.record = RecordReader().read(in, m_source + " (" + where + ".embedded_record)");
      out.fromEmbeddedCopy = true;
    } else if (fs::is_regular_file(out.recordPath, ec)) {
      out.record = RecordReader().readFile(out.recordPath);  // a broken referenced file is an error, not a fallback
    } else if (!embedded.empty()) {
      std::istringstream in(embedded);
      out.record = RecordReader().read(in, m_source + " (" + where + ".embedded_record)");
      out.fromEmbeddedCopy = true;
    } else {
      fail(0, where + ".record: '" + out.recordPath + "' not found and no embedded copy");
    }
    out.notes = optString(b, "notes", "", where);
    out.embedment_m = optNumber(b, "embedment_m", where);
    if (out.embedment_m && !(*out.embedment_m > 0.0)) fail(0, where + ".embedment_m: expected a length > 0 or null");
    if (b.contains("markers") && !b["markers"].is_null()) {
      const json& m = b["markers"];
      if (!m.is_object()) fail(0, where + ".markers: expected an object");
      allowOnly(m, where + ".markers",
                {"impact_time_s", "precompression_N", "time_shift_s", "use_force_channels", "use_motion_channels"});
      out.impactTime_s = optNumber(m, "impact_time_s", where + ".markers");
      out.precompression_N = optNumber(m, "precompression_N", where + ".markers");
      out.timeShift_s = optNumber(m, "time_shift_s", where + ".markers").value_or(0.0);
      out.useForceChannel = optSwitches(m, "use_force_channels", out.record.force_N.size(), where + ".markers");
      out.useMotionChannel = optSwitches(m, "use_motion_channels", out.record.motion.size(), where + ".markers");
    }
    if (b.contains("conditioning") && !b["conditioning"].is_null()) {
      allowOnly(b["conditioning"], where + ".conditioning",
                {"zero_line", "final_set_m", "strain_zero_after_blow", "force_calibration", "motion_calibration"});
      ConditioningParams cp;
      try {
        driftOptionsFromJson(b["conditioning"], cp, where + ".conditioning");
      } catch (const std::invalid_argument& e) {
        fail(0, e.what());
      }
      const auto channelsMatch = [&](const std::vector<double>& f, std::size_t n, const char* what) {
        if (!f.empty() && f.size() != n)
          fail(0, where + ".conditioning." + what + ": " + std::to_string(f.size()) + " factors for " +
                      std::to_string(n) + " channels");
      };
      channelsMatch(cp.forceCalibration, out.record.force_N.size(), "force_calibration");
      channelsMatch(cp.motionCalibration, out.record.motion.size(), "motion_calibration");
      out.zeroLine = cp.zeroLine;
      out.finalSet_m = cp.finalSet_m;
      out.strainZeroAfterBlow = cp.strainZeroAfterBlow;
      out.forceCalibration = cp.forceCalibration;
      out.motionCalibration = cp.motionCalibration;
    }
    if (b.contains("solutions")) {
      if (!b["solutions"].is_array()) fail(0, where + ".solutions: expected an array");
      for (std::size_t k = 0; k < b["solutions"].size(); ++k) {
        const std::string w = where + ".solutions[" + std::to_string(k) + "]";
        const json& s = b["solutions"][k];
        if (!s.is_object()) fail(0, w + ": expected an object");
        allowOnly(
            s, w,
            {"name", "method", "preferred", "S0_N", "quake_m", "damping_Nspm", "results", "pile_model", "soil_top_m"});
        ProjectSolution sol;
        sol.name = optString(s, "name", "solution " + std::to_string(k + 1), w);
        sol.method = optString(s, "method", "inspection", w);
        try {
          sol.pileModel = parsePileModelKind(optString(s, "pile_model", "characteristics", w));
        } catch (const std::invalid_argument& e) {
          fail(0, w + ".pile_model: " + e.what());
        }
        if (const std::optional<double> top = optNumber(s, "soil_top_m", w)) {
          if (!(*top >= 0.0)) fail(0, w + ".soil_top_m: expected a depth >= 0 or null");
          sol.soilTop_m = *top;
        }
        if (!s.contains("preferred") || !s["preferred"].is_boolean()) fail(0, w + ".preferred: expected true or false");
        sol.preferred = s["preferred"].get<bool>();
        sol.soil.ultimate_N = numbers(s, "S0_N", w);
        sol.soil.quake_m = numbers(s, "quake_m", w);
        sol.soil.damping_Nspm = numbers(s, "damping_Nspm", w);
        if (sol.soil.quake_m.size() != sol.soil.ultimate_N.size() ||
            sol.soil.damping_Nspm.size() != sol.soil.ultimate_N.size() || sol.soil.ultimate_N.size() < 2)
          fail(0, w + ": S0_N, quake_m and damping_Nspm need the same length (>= 2)");
        if (!s.contains("results")) fail(0, w + ".results: expected an object or null");
        sol.hasResults = false;
        if (!s["results"].is_null()) results(s["results"], w + ".results", sol);
        out.solutions.push_back(std::move(sol));
      }
      if (std::count_if(out.solutions.begin(), out.solutions.end(), [](const auto& s) { return s.preferred; }) > 1)
        fail(0, where + ".solutions: more than one solution is marked preferred");
    }
    return out;
  }

  std::string m_source;
  std::string m_folder;
  bool m_embeddedOnly = false;
};

json solutionJson(const ProjectSolution& s) {
  auto arr = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  auto two = [](const std::array<double, 2>& a) { return std::vector<double>{a[0], a[1]}; };
  json results = nullptr;
  if (s.hasResults) {
    const MatchQuality& q = s.quality;
    results = {{"precompression_N", s.precompression_N},
               {"quality",
                {{"mq", q.quality},
                 {"e1_N", q.e1},
                 {"e2_N", q.e2},
                 {"e3_N", q.e3},
                 {"cr1_N", q.cr1},
                 {"cr2_N", q.cr2},
                 {"cr3_N", q.cr3},
                 {"max_force_N", q.maxForce}}},
               {"max_damping_N", s.maxDamping_N},
               {"capacity_range_N", two(s.capacityRange_N)},
               {"toe_range_N", two(s.toeRange_N)},
               {"shaft_range_N", two(s.shaftRange_N)},
               {"precompression_share_N", arr(s.precompressionShare_N)},
               {"iterations", s.iterations},
               {"runtime_s", s.runtime_s}};
  }
  json out = {{"name", s.name},
              {"method", s.method},
              {"pile_model", toString(s.pileModel)},
              {"preferred", s.preferred},
              {"S0_N", arr(s.soil.ultimate_N)},
              {"quake_m", arr(s.soil.quake_m)},
              {"damping_Nspm", arr(s.soil.damping_Nspm)},
              {"results", results}};
  if (s.soilTop_m >= 0.0) out["soil_top_m"] = s.soilTop_m;  // only when given
  return out;
}

//! A path as stored: relative to \p folder (also with ".."), so that a project folder can move together
//! with its records; absolute only when no relative path exists (another root).
std::string storedPath(const std::string& path, const fs::path& folder) {
  const fs::path abs = fs::absolute(path).lexically_normal();
  const fs::path rel = abs.lexically_relative(folder);
  return rel.empty() ? abs.generic_string() : rel.generic_string();
}

}  // namespace

Project ProjectFile::read(std::istream& in, const std::string& sourceName, const std::string& folder) {
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes) break;
  }
  return Parser(sourceName, folder).parse(text);
}

Project ProjectFile::read(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw RecordError(path, 0, "cannot open the project file");
  if (size > kMaxBytes)
    throw RecordError(path, 0, "the file is larger than " + std::to_string(kMaxBytes >> 20) + " MB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open the project file");
  return read(in, path, fs::absolute(path).parent_path().string());
}

json ProjectFile::blowToJson(const ProjectBlow& b, const std::string& folder, bool embedRecord) {
  json solutions = json::array();
  for (const auto& s : b.solutions) solutions.push_back(solutionJson(s));
  json jb{{"record", b.recordPath.empty() ? std::string() : storedPath(b.recordPath, folder)},
          {"markers",
           {{"impact_time_s", b.impactTime_s ? json(*b.impactTime_s) : json(nullptr)},
            {"precompression_N", b.precompression_N ? json(*b.precompression_N) : json(nullptr)},
            {"time_shift_s", b.timeShift_s}}},
          {"notes", b.notes},
          {"solutions", solutions}};
  // Channel switches only when a channel is excluded, so that older readers keep reading most files.
  const auto allOn = [](const std::vector<bool>& v) {
    return std::all_of(v.begin(), v.end(), [](bool on) { return on; });
  };
  if (!allOn(b.useForceChannel)) jb["markers"]["use_force_channels"] = b.useForceChannel;
  if (!allOn(b.useMotionChannel)) jb["markers"]["use_motion_channels"] = b.useMotionChannel;
  if (const ConditioningParams cp = b.conditioning(); hasDriftCorrections(cp) || cp.finalSet_m)
    jb["conditioning"] = driftOptionsToJson(cp);
  if (b.embedment_m) jb["embedment_m"] = *b.embedment_m;  // only when given
  if (embedRecord) {
    std::ostringstream embedded;
    RecordWriter(b.record.sourceUnits).write(b.record, embedded);
    jb["embedded_record"] = embedded.str();
  }
  return jb;
}

ProjectBlow ProjectFile::blowFromJson(const json& blow, const std::string& sourceName, const std::string& where,
                                      const std::string& folder) {
  return Parser(sourceName, folder, true).blowOf(blow, where);
}

void ProjectFile::write(const Project& project, const std::string& path, bool embedRecords) {
  const fs::path folder = fs::absolute(path).parent_path().lexically_normal();
  json j;
  j["format"] = kFormat;
  j["version"] = Project::kVersion;
  j["name"] = project.name;
  j["units"] = project.units == units::System::US ? "us" : "si";
  j["pile_model"] = toString(project.pileModel);
  j["notes"] = project.notes;
  if (const SiteInfo& s = project.site; !s.empty())  // only when given, like the other optional keys
    j["site"] = {{"site", s.site},          {"pile", s.pile},
                 {"test_date", s.testDate}, {"operator", s.operatorName},
                 {"hammer", s.hammer},      {"instrument", s.instrument}};
  j["load_test"] = project.loadTestPath ? json(storedPath(*project.loadTestPath, folder)) : json(nullptr);
  json blows = json::array();
  for (const ProjectBlow& b : project.blows) blows.push_back(blowToJson(b, folder.string(), embedRecords));
  j["blows"] = blows;
  const std::string text = j.dump(2) + "\n";
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace dm

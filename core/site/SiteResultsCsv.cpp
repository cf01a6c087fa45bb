#include "site/SiteResultsCsv.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

namespace dm {

namespace {

//! A text cell, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csvText(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvNumber(const std::optional<double>& v, double unit) {
  if (!v || !std::isfinite(*v)) return {};
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.12g", *v / unit);
  return buf.data();
}

}  // namespace

std::vector<std::string> SiteResultsCsv::columns(units::System system) {
  const bool us = system == units::System::US;
  const std::string force = us ? "kip" : "kN";
  const std::string damping = us ? "s/ft" : "s/m";
  const std::string quake = us ? "in" : "mm";
  return {"pile",
          "event",
          "date",
          "blow",
          us ? "depth_ft" : "depth_m",
          "capacity_" + force,
          "shaft_" + force,
          "toe_" + force,
          "J_s_" + damping,
          "J_t_" + damping,
          "Q_s_" + quake,
          "Q_t_" + quake,
          "MQ",
          "data_quality"};
}

void SiteResultsCsv::write(std::ostream& out, const std::vector<SiteEventResult>& events, units::System system) {
  const bool us = system == units::System::US;
  const double length = us ? units::ft : 1.0;
  const double force = us ? units::kip : units::kN;
  // Smith damping in s/m over s/ft: J [s/ft] = J [s/m] * 0.3048, i.e. divide by 1 / 0.3048.
  const double damping = us ? 1.0 / units::ft : 1.0;
  const double quake = us ? units::inch : 1.0e-3;
  const std::vector<std::string> names = columns(system);
  for (std::size_t i = 0; i < names.size(); ++i) out << (i > 0 ? "," : "") << names[i];
  out << "\n";
  for (const SiteEventResult& e : events) {
    out << csvText(e.pileName) << "," << toString(e.event.kind) << "," << e.event.dateTime << ",";
    if (!e.blow) {
      out << ",,,,,,,,,,\n";
      continue;
    }
    const SiteResult& r = e.blow->result;
    out << e.blow->number << "," << csvNumber(e.blow->depth_m, length) << "," << csvNumber(r.capacity_N, force) << ","
        << csvNumber(r.shaft_N, force) << "," << csvNumber(r.toe_N, force) << ","
        << csvNumber(r.smithShaft_spm, damping) << "," << csvNumber(r.smithToe_spm, damping) << ","
        << csvNumber(r.quakeShaft_m, quake) << "," << csvNumber(r.quakeToe_m, quake) << ","
        << csvNumber(r.matchQuality, 1.0) << "," << (r.dataQuality ? toString(*r.dataQuality) : std::string()) << "\n";
  }
}

}  // namespace dm

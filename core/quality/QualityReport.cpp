#include "quality/QualityReport.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/JsonNumber.h"

namespace dm {

void QualityReport::add(QualityCheck check) { m_checks.push_back(std::move(check)); }

const QualityCheck* QualityReport::find(const std::string& name) const {
  for (const auto& c : m_checks)
    if (c.name == name) return &c;
  return nullptr;
}

QualityStatus QualityReport::overall() const {
  QualityStatus s = QualityStatus::Pass;
  for (const auto& c : m_checks) s = worse(s, c.status);
  return s;
}

std::optional<double> QualityReport::faultStart_s() const {
  std::optional<double> out;
  for (const auto& c : m_checks)
    if (c.status != QualityStatus::Pass && c.faultStart_s)
      out = out ? std::min(*out, *c.faultStart_s) : *c.faultStart_s;
  return out;
}

std::optional<double> QualityReport::faultEnd_s() const {
  std::optional<double> out;
  for (const auto& c : m_checks)
    if (c.status != QualityStatus::Pass && c.faultEnd_s) out = out ? std::max(*out, *c.faultEnd_s) : *c.faultEnd_s;
  return out;
}

std::string QualityReport::summary(QualityStatus atLeast) const {
  std::string out;
  for (const auto& c : m_checks) {
    if (c.status < atLeast || c.status == QualityStatus::Pass) continue;
    if (!out.empty()) out += "; ";
    out += c.name;
    for (std::size_t i = 0; i < c.channels.size(); ++i) out += (i == 0 ? " " : ", ") + c.channels[i];
  }
  return out;
}

nlohmann::json toJson(const QualityCheck& check) {
  nlohmann::json j{{"name", check.name},
                   {"status", toString(check.status)},
                   {"value", jsonNumber(check.value)},
                   {"limit", jsonNumber(check.limit)},
                   {"unit", check.unit},
                   {"message", check.message}};
  // How value is held against limit (issue #15, C): both are the same kind of number; a band gives both ends.
  j["rule"] = toString(check.rule);
  if (check.rule == LimitRule::Within)
    j["band"] = nlohmann::json::array({jsonNumber(check.bandLow), jsonNumber(check.bandHigh)});
  if (!check.channels.empty()) j["channels"] = check.channels;
  if (check.faultStart_s) j["fault_start_s"] = *check.faultStart_s;
  if (check.faultEnd_s) j["fault_end_s"] = *check.faultEnd_s;
  return j;
}

nlohmann::json QualityReport::toJson(bool onlyFlagged) const {
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : m_checks)
    if (!onlyFlagged || c.status != QualityStatus::Pass) checks.push_back(dm::toJson(c));
  nlohmann::json j{{"status", toString(overall())}, {"checks", checks}};
  if (const auto s = faultStart_s()) j["fault_start_s"] = *s;
  if (const auto e = faultEnd_s()) j["fault_end_s"] = *e;
  return j;
}

}  // namespace dm

#include "site/SiteEvent.h"

#include <chrono>
#include <regex>

namespace dm {

bool SiteEvent::validDateTime(const std::string& text) {
  static const std::regex form(R"((\d{4})-(\d{2})-(\d{2})(?:T(\d{2}):(\d{2})(?::(\d{2}))?)?)");
  std::smatch m;
  if (!std::regex_match(text, m, form)) return false;
  const std::chrono::year_month_day date{std::chrono::year(std::stoi(m[1].str())),
                                         std::chrono::month(static_cast<unsigned>(std::stoi(m[2].str()))),
                                         std::chrono::day(static_cast<unsigned>(std::stoi(m[3].str())))};
  if (!date.ok()) return false;
  if (m[4].matched && (std::stoi(m[4].str()) > 23 || std::stoi(m[5].str()) > 59)) return false;
  return !m[6].matched || std::stoi(m[6].str()) <= 59;
}

}  // namespace dm

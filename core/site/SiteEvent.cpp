#include "site/SiteEvent.h"

#include <chrono>
#include <regex>
#include <stdexcept>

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

double SiteEvent::days(const std::string& text) {
  if (!validDateTime(text)) throw std::invalid_argument("\"" + text + "\" is not a valid date and time");
  const std::chrono::year_month_day date{std::chrono::year(std::stoi(text.substr(0, 4))),
                                         std::chrono::month(static_cast<unsigned>(std::stoi(text.substr(5, 2)))),
                                         std::chrono::day(static_cast<unsigned>(std::stoi(text.substr(8, 2))))};
  double day = static_cast<double>(std::chrono::sys_days(date).time_since_epoch().count());
  if (text.size() >= 16) day += (std::stoi(text.substr(11, 2)) * 60.0 + std::stoi(text.substr(14, 2))) / 1440.0;
  if (text.size() >= 19) day += std::stoi(text.substr(17, 2)) / 86400.0;
  return day;
}

}  // namespace dm

#include "drive/DrivingLog.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace dm {

namespace {

// Cumulative counts are sums of fractional blows (blow counts per ft converted to per 0.25 m): a blow
// exactly at the end of an increment must not fall into the next one by a rounding error.
constexpr double kBlowTolerance = 1e-9;

}  // namespace

DrivingLog::DrivingLog(std::vector<DrivingLogRow> rows) : m_rows(std::move(rows)) {
  for (std::size_t i = 0; i < m_rows.size(); ++i) {
    const DrivingLogRow& r = m_rows[i];
    const std::string where = "driving log row " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(r.fromDepth_m) || !std::isfinite(r.depth_m))
      throw std::invalid_argument(where + "the depth is not finite");
    if (!(r.depth_m > r.fromDepth_m)) throw std::invalid_argument(where + "the depth does not increase");
    if (i > 0 && std::abs(r.fromDepth_m - m_rows[i - 1].depth_m) > 1e-9)
      throw std::invalid_argument(where + "does not start where the row before ends");
    if (!std::isfinite(r.blowsPer025m) || r.blowsPer025m < 0.0)
      throw std::invalid_argument(where + "the blow count must be finite and >= 0");
    if (r.stroke_m && !(std::isfinite(*r.stroke_m) && *r.stroke_m > 0.0))
      throw std::invalid_argument(where + "the stroke must be finite and > 0");
  }
}

double DrivingLog::totalBlows() const {
  double n = 0.0;
  for (const DrivingLogRow& r : m_rows) n += r.blows();
  return n;
}

std::optional<std::size_t> DrivingLog::incrementOfBlow(int blow) const {
  if (blow < 1) return std::nullopt;
  double before = 0.0;
  for (std::size_t i = 0; i < m_rows.size(); ++i) {
    const double after = before + m_rows[i].blows();
    if (static_cast<double>(blow) <= after + kBlowTolerance && m_rows[i].blows() > 0.0) return i;
    before = after;
  }
  return std::nullopt;
}

std::optional<double> DrivingLog::depthOfBlow_m(int blow) const {
  const std::optional<std::size_t> at = incrementOfBlow(blow);
  if (!at) return std::nullopt;
  double before = 0.0;
  for (std::size_t i = 0; i < *at; ++i) before += m_rows[i].blows();
  const DrivingLogRow& r = m_rows[*at];
  const double share = std::min(1.0, (static_cast<double>(blow) - before) / r.blows());
  return r.fromDepth_m + share * (r.depth_m - r.fromDepth_m);
}

}  // namespace dm

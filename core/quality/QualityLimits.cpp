#include "quality/QualityLimits.h"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace dm {

namespace {

enum class Direction { TooLarge, TooSmall };

struct Entry {
  const char* key;
  Direction direction;
};

//! The limits in JSON order, with how they are read; one table for validate, load and save.
template <class Limits, class Pair>
std::vector<std::pair<Entry, Pair*>> entries(Limits& l) {
  return {{{"proportionality_ratio", Direction::TooLarge}, &l.proportionalityRatio},
          {{"proportionality_shift_s", Direction::TooLarge}, &l.proportionalityShift_s},
          {{"force_agreement_ratio", Direction::TooLarge}, &l.forceAgreementRatio},
          {{"motion_agreement_ratio", Direction::TooLarge}, &l.motionAgreementRatio},
          {{"end_velocity_ratio", Direction::TooLarge}, &l.endVelocityRatio},
          {{"final_set_ratio", Direction::TooLarge}, &l.finalSetRatio},
          {{"clipping_run_samples", Direction::TooLarge}, &l.clippingRun_samples},
          {{"loose_gauge_ratio", Direction::TooLarge}, &l.looseGaugeRatio},
          {{"pretrigger_offset_ratio", Direction::TooLarge}, &l.pretriggerOffsetRatio},
          {{"pretrigger_noise_ratio", Direction::TooLarge}, &l.pretriggerNoiseRatio},
          {{"sampling_rate_Hz", Direction::TooSmall}, &l.samplingRate_Hz},
          {{"samples_per_2L_c", Direction::TooSmall}, &l.samplesPerTwoLc},
          {{"length_after_impact_Lc", Direction::TooSmall}, &l.lengthAfterImpact_Lc},
          {{"wave_speed_ratio", Direction::TooLarge}, &l.waveSpeedRatio},
          {{"calibration_factor_deviation", Direction::TooLarge}, &l.calibrationFactorDeviation},
          {{"ru_over_fmx", Direction::TooLarge}, &l.ruOverFmx},
          {{"toe_mobilization", Direction::TooSmall}, &l.toeMobilization}};
}

}  // namespace

void QualityLimits::validate() const {
  for (const auto& [e, p] : entries<const QualityLimits, const LimitPair>(*this)) {
    const std::string key = e.key;
    if (!std::isfinite(p->warn) || !std::isfinite(p->fail) || p->warn < 0.0 || p->fail < 0.0)
      throw std::invalid_argument("data-quality limit " + key + ": warn and fail must be finite and >= 0");
    if (e.direction == Direction::TooLarge && p->warn > p->fail)
      throw std::invalid_argument("data-quality limit " + key + ": warn must not exceed fail");
    if (e.direction == Direction::TooSmall && p->warn < p->fail)
      throw std::invalid_argument("data-quality limit " + key + ": warn must not be below fail (smaller is worse)");
  }
  if (!(waveSpeedClarity > 0.0 && waveSpeedClarity < 1.0))
    throw std::invalid_argument("data-quality limit wave_speed_clarity must be in (0, 1)");
}

nlohmann::json QualityLimits::toJson() const {
  nlohmann::json j;
  for (const auto& [e, p] : entries<const QualityLimits, const LimitPair>(*this))
    j[e.key] = {{"warn", p->warn}, {"fail", p->fail}};
  j["wave_speed_clarity"] = waveSpeedClarity;
  return j;
}

QualityLimits QualityLimits::fromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("data-quality limits: expected a JSON object");
  QualityLimits l;
  const auto table = entries<QualityLimits, LimitPair>(l);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key == "wave_speed_clarity") {
      if (!it->is_number()) throw std::invalid_argument("data-quality limits: wave_speed_clarity: expected a number");
      l.waveSpeedClarity = it->get<double>();
      continue;
    }
    LimitPair* target = nullptr;
    for (const auto& [e, p] : table)
      if (key == e.key) target = p;
    if (target == nullptr) throw std::invalid_argument("data-quality limits: unknown key \"" + key + "\"");
    if (!it->is_object())
      throw std::invalid_argument("data-quality limits: " + key + ": expected {\"warn\", \"fail\"}");
    for (auto f = it->begin(); f != it->end(); ++f) {
      if (!f->is_number())
        throw std::invalid_argument("data-quality limits: " + key + "." + f.key() + ": expected a number");
      if (f.key() == "warn") {
        target->warn = f->get<double>();
      } else if (f.key() == "fail") {
        target->fail = f->get<double>();
      } else {
        throw std::invalid_argument("data-quality limits: " + key + ": unknown key \"" + f.key() + "\"");
      }
    }
  }
  l.validate();
  return l;
}

QualityLimits QualityLimits::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the limits file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON: " + e.what());
  }
  try {
    return fromJson(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

void QualityLimits::saveFile(const std::string& path) const {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << toJson().dump(2) << "\n";
  if (!out) throw std::runtime_error("write failed: " + path);
}

}  // namespace dm

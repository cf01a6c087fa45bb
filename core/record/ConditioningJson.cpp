#include "record/ConditioningJson.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace dm {

namespace {

std::vector<double> factors(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j[key].is_array()) throw std::invalid_argument(where + "." + key + " must be an array of numbers");
  std::vector<double> out;
  for (const auto& x : j[key]) {
    if (!x.is_number()) throw std::invalid_argument(where + "." + key + " must be an array of numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

std::string factorText(const std::vector<double>& f, char letter) {
  std::string out;
  char buf[48];
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k] == 1.0) continue;
    std::snprintf(buf, sizeof(buf), "%s%c%zu x %.3f", out.empty() ? "" : ", ", letter, k + 1, f[k]);
    out += buf;
  }
  return out;
}

}  // namespace

nlohmann::json driftOptionsToJson(const ConditioningParams& p) {
  nlohmann::json j{{"zero_line", zeroLineName(p.zeroLine)},
                   {"final_set_m", p.finalSet_m ? nlohmann::json(*p.finalSet_m) : nlohmann::json(nullptr)},
                   {"strain_zero_after_blow", p.strainZeroAfterBlow},
                   {"force_calibration", p.forceCalibration},
                   {"motion_calibration", p.motionCalibration}};
  return j;
}

void driftOptionsFromJson(const nlohmann::json& j, ConditioningParams& p, const std::string& where) {
  if (!j.is_object()) throw std::invalid_argument(where + " must be an object");
  if (j.contains("zero_line")) {
    if (!j["zero_line"].is_string()) throw std::invalid_argument(where + ".zero_line must be a string");
    try {
      p.zeroLine = parseZeroLine(j["zero_line"].get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  }
  if (j.contains("final_set_m")) {
    if (j["final_set_m"].is_null()) {
      p.finalSet_m.reset();
    } else if (j["final_set_m"].is_number()) {
      p.finalSet_m = j["final_set_m"].get<double>();
    } else {
      throw std::invalid_argument(where + ".final_set_m must be a number or null");
    }
  }
  if (j.contains("strain_zero_after_blow")) {
    if (!j["strain_zero_after_blow"].is_boolean())
      throw std::invalid_argument(where + ".strain_zero_after_blow must be true or false");
    p.strainZeroAfterBlow = j["strain_zero_after_blow"].get<bool>();
  }
  if (j.contains("force_calibration")) p.forceCalibration = factors(j, "force_calibration", where);
  if (j.contains("motion_calibration")) p.motionCalibration = factors(j, "motion_calibration", where);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
}

nlohmann::json conditioningToJson(const ConditioningParams& p, const BlowSignals& blow) {
  nlohmann::json j = driftOptionsToJson(p);
  j["zero_line_shift_mps2"] = blow.zeroLineShift_mps2;
  j["force_zero_N"] = blow.forceZero_N;
  return j;
}

bool hasDriftCorrections(const ConditioningParams& p) {
  if (p.zeroLine != ZeroLine::None || p.strainZeroAfterBlow) return true;
  for (const std::vector<double>* f : {&p.forceCalibration, &p.motionCalibration})
    for (double x : *f)
      if (x != 1.0) return true;
  return false;
}

std::string describeDriftCorrections(const ConditioningParams& p, const BlowSignals& blow) {
  if (!hasDriftCorrections(p)) return "no drift or calibration corrections";
  std::string out;
  char buf[128];
  if (p.zeroLine != ZeroLine::None) {
    std::snprintf(buf, sizeof(buf), "zero line %s (%.4g m/s^2 removed after impact)", zeroLineName(p.zeroLine),
                  blow.zeroLineShift_mps2);
    out += buf;
  }
  if (p.strainZeroAfterBlow) {
    std::snprintf(buf, sizeof(buf), "%sstrain zero after the blow (%.4g kN)", out.empty() ? "" : "; ",
                  blow.forceZero_N / 1e3);
    out += buf;
  }
  const std::string f = factorText(p.forceCalibration, 'F');
  const std::string m = factorText(p.motionCalibration, 'A');
  if (!f.empty() || !m.empty())
    out += (out.empty() ? "" : "; ") + std::string("calibration ") + f + (f.empty() || m.empty() ? "" : ", ") + m;
  return out;
}

}  // namespace dm

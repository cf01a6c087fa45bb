#include "synth/SynthFault.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace dm {

namespace {

struct ParamSpec {
  const char* name;
  double lo;  //!< allowed range of the value
  double hi;
  bool integer;
};

struct FaultInfo {
  const char* name;
  std::vector<ParamSpec> params;
};

const std::vector<FaultInfo>& catalogue() {
  static const std::vector<FaultInfo> c{
      {"accel_zero_shift", {{"channel", 1, 2, true}, {"shift", -0.5, 0.5, false}}},
      {"loose_gauge",
       {{"channel", 1, 2, true},
        {"amplitude", 0.0, 0.5, false},
        {"frequency_Hz", 100, 20000, false},
        {"decay_ms", 0.1, 1000, false}}},
      {"bending", {{"amplitude", -0.5, 0.5, false}}},
      {"accel_calibration", {{"channel", 0, 2, true}, {"factor", 0.2, 5.0, false}}},
      {"strain_calibration", {{"channel", 0, 2, true}, {"factor", 0.2, 5.0, false}}},
      {"clipping", {{"fraction", 0.05, 1.0, false}}},
      {"strain_offset", {{"channel", 1, 2, true}, {"offset", -0.5, 0.5, false}}},
      {"wave_speed", {{"factor", 0.5, 2.0, false}}},
  };
  return c;
}

class Fault final : public SynthFault {
 public:
  Fault(std::string name, std::map<std::string, double> values, nlohmann::json spec)
      : m_name(std::move(name)), m_v(std::move(values)), m_spec(std::move(spec)) {}
  [[nodiscard]] std::string name() const override { return m_name; }
  [[nodiscard]] std::string expectedCheck() const override {
    if (m_name == "accel_zero_shift") return "velocity_drift";
    if (m_name == "loose_gauge") return "loose_gauge";
    if (m_name == "bending") return "force_agreement";
    if (m_name == "accel_calibration") return v("channel") == 0 ? "proportionality" : "motion_agreement";
    if (m_name == "strain_calibration") return v("channel") == 0 ? "proportionality" : "force_agreement";
    if (m_name == "clipping") return "clipping";
    if (m_name == "strain_offset") return "pretrigger";
    return "wave_speed";
  }
  void apply(Record& rec, const SynthHistory& truth, double impactTime_s) const override {
    const Eigen::Index n = rec.time_s.size();
    const double fmx = truth.force_N.lpNorm<Eigen::Infinity>();
    const auto channels = [&](std::vector<Eigen::VectorXd>& chs) {
      std::vector<Eigen::VectorXd*> out;
      const int c = static_cast<int>(v("channel"));
      for (std::size_t k = 0; k < chs.size(); ++k)
        if (c == 0 || static_cast<std::size_t>(c) == k + 1) out.push_back(&chs[k]);
      if (out.empty())
        throw std::invalid_argument("fault '" + m_name + "': the record has no channel " + std::to_string(c));
      return out;
    };
    if (m_name == "accel_zero_shift") {
      for (Eigen::VectorXd* ch : channels(rec.motion)) {
        const double step = v("shift") * ch->lpNorm<Eigen::Infinity>();
        for (Eigen::Index j = 0; j < n; ++j)
          if (rec.time_s(j) >= impactTime_s) (*ch)(j) += step;
      }
    } else if (m_name == "loose_gauge") {
      const double tau = v("decay_ms") * 1e-3;
      for (Eigen::VectorXd* ch : channels(rec.force_N))
        for (Eigen::Index j = 0; j < n; ++j) {
          const double s = rec.time_s(j) - impactTime_s;
          if (s > 0.0)
            (*ch)(j) +=
                v("amplitude") * fmx * std::sin(2.0 * std::numbers::pi * v("frequency_Hz") * s) * std::exp(-s / tau);
        }
    } else if (m_name == "bending") {
      if (rec.force_N.size() < 2) throw std::invalid_argument("fault 'bending' needs two strain channels");
      rec.force_N[0] += v("amplitude") * truth.force_N;
      rec.force_N[1] -= v("amplitude") * truth.force_N;
    } else if (m_name == "accel_calibration") {
      for (Eigen::VectorXd* ch : channels(rec.motion)) *ch *= v("factor");
    } else if (m_name == "strain_calibration") {
      for (Eigen::VectorXd* ch : channels(rec.force_N)) *ch *= v("factor");
    } else if (m_name == "clipping") {
      for (Eigen::VectorXd& ch : rec.motion) {
        const double level = v("fraction") * ch.lpNorm<Eigen::Infinity>();
        ch = ch.cwiseMax(-level).cwiseMin(level);
      }
    } else if (m_name == "strain_offset") {
      for (Eigen::VectorXd* ch : channels(rec.force_N)) ch->array() += v("offset") * fmx;
    } else {  // wave_speed: the operator entered c x factor; E = rho c^2 follows it
      std::vector<PileSegment> segs = rec.pile.segments();
      for (PileSegment& s : segs) s.modulus_Pa *= v("factor") * v("factor");
      rec.pile = PileModel(std::move(segs));
    }
  }
  [[nodiscard]] nlohmann::json toJson() const override {
    nlohmann::json j{{"name", m_name}, {"check", expectedCheck()}, {"spec", m_spec}};
    for (const auto& [k, x] : m_v) j[k] = x;
    return j;
  }

 private:
  [[nodiscard]] double v(const std::string& key) const { return m_v.at(key); }
  std::string m_name;
  std::map<std::string, double> m_v;
  nlohmann::json m_spec;
};

}  // namespace

std::unique_ptr<SynthFault> makeSynthFault(const nlohmann::json& spec, std::uint64_t seed, std::size_t index) {
  if (!spec.is_object() || !spec.contains("name") || !spec.at("name").is_string())
    throw std::invalid_argument("a fault must be an object with a string \"name\"");
  const std::string name = spec.at("name").get<std::string>();
  const FaultInfo* info = nullptr;
  std::string known;
  for (const FaultInfo& f : catalogue()) {
    if (name == f.name) info = &f;
    known += (known.empty() ? "" : ", ") + std::string(f.name);
  }
  if (info == nullptr) throw std::invalid_argument("unknown fault '" + name + "' (known: " + known + ")");
  for (const auto& [key, value] : spec.items()) {
    (void)value;
    bool ok = key == "name";
    for (const ParamSpec& p : info->params) ok = ok || key == p.name;
    if (!ok) throw std::invalid_argument("fault '" + name + "': unknown key \"" + key + "\"");
  }
  // Its own generator, so the gauge noise of the record is the same with and without the fault.
  std::mt19937_64 rng(seed ^ (0x9E3779B97F4A7C15ULL * (index + 1)));
  std::map<std::string, double> values;
  for (const ParamSpec& p : info->params) {
    const std::string where = "fault '" + name + "': \"" + p.name + "\"";
    if (!spec.contains(p.name)) throw std::invalid_argument(where + " is missing");
    const nlohmann::json& x = spec.at(p.name);
    double value = 0.0;
    if (x.is_number()) {
      value = x.get<double>();
    } else if (x.is_array() && x.size() == 2 && x[0].is_number() && x[1].is_number() && !p.integer) {
      const double lo = x[0].get<double>();
      const double hi = x[1].get<double>();
      if (!(lo <= hi)) throw std::invalid_argument(where + ": range [lo, hi] needs lo <= hi");
      value = lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
    } else {
      throw std::invalid_argument(where + (p.integer ? " must be a number" : " must be a number or a range [lo, hi]"));
    }
    if (!std::isfinite(value) || value < p.lo || value > p.hi || (p.integer && value != std::floor(value)))
      throw std::invalid_argument(where + " = " + std::to_string(value) + " is outside [" + std::to_string(p.lo) +
                                  ", " + std::to_string(p.hi) + "]" + (p.integer ? " or not an integer" : ""));
    values[p.name] = value;
  }
  return std::make_unique<Fault>(name, std::move(values), spec);
}

}  // namespace dm

#include "diagnose/DiagnosisJson.h"

#include <cmath>

namespace dm {

namespace {
nlohmann::json gapJson(const MatchQuality& q) {
  return {{"match_quality", q.quality},
          {"E1_N", q.e1},
          {"E2_N", q.e2},
          {"E3_N", q.e3},
          {"CR1_N", q.cr1},
          {"CR2_N", q.cr2},
          {"CR3_N", q.cr3}};
}

nlohmann::json candidateJson(const CandidateResult& c) {
  nlohmann::json params = nlohmann::json::object();
  const EffectInfo& info = effectInfo(c.effect.kind);
  for (std::size_t k = 0; k < info.parameters.size(); ++k) params[info.parameters[k].name] = c.effect.values[k];
  auto orNull = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"name", info.name},
          {"improvement", c.improvement},
          {"round_improvement", c.roundImprovement},
          {"score", c.score},
          {"parameters", params},
          {"significant", c.significant},
          {"zero_line_score", orNull(c.zeroLineScore)},
          {"zero_line_improvement", orNull(c.zeroLineImprovement)},
          {"material", c.material},
          {"match_quality", c.matchQuality},
          {"capacity_N", c.solution.capacity()}};
}

nlohmann::json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

nlohmann::json diagnosisToJson(const Diagnosis& d, bool curves) {
  nlohmann::json j;
  j["status"] = d.status == DiagnosisStatus::Completed ? "completed" : "cancelled";
  j["baseline_match_quality"] = d.baselineQuality();
  j["noise_level_N"] = d.noiseLevel_N;
  j["windows"] = nlohmann::json::array();
  for (const DisagreementWindow& w : d.windows)
    j["windows"].push_back({{"from_s", w.from_s},
                            {"to_s", w.to_s},
                            {"peak_s", w.peak_s},
                            {"region", toString(w.region)},
                            {"meaning", w.meaning},
                            {"mean_error_N", w.meanError_N}});
  j["candidates"] = nlohmann::json::array();
  if (!d.rounds.empty())
    for (const CandidateResult& c : d.rounds.front().candidates) j["candidates"].push_back(candidateJson(c));
  j["rounds"] = nlohmann::json::array();
  for (const DiagnosisRound& r : d.rounds) {
    nlohmann::json rj;
    rj["candidates"] = nlohmann::json::array();
    for (const CandidateResult& c : r.candidates) rj["candidates"].push_back(candidateJson(c));
    rj["chosen"] = r.chosen >= 0
                       ? nlohmann::json(effectInfo(r.candidates[static_cast<std::size_t>(r.chosen)].effect.kind).name)
                       : nlohmann::json(nullptr);
    j["rounds"].push_back(rj);
  }
  j["chosen"] = nlohmann::json::array();
  j["chosen_parameters"] = nlohmann::json::array();
  for (const ModelEffect& e : d.chosen.effects()) {
    const EffectInfo& info = effectInfo(e.kind);
    j["chosen"].push_back(info.name);
    nlohmann::json p = nlohmann::json::object();
    for (std::size_t k = 0; k < info.parameters.size(); ++k) p[info.parameters[k].name] = e.values[k];
    j["chosen_parameters"].push_back({{"name", info.name}, {"parameters", p}});
  }
  j["final_match_quality"] = d.finalQuality();
  j["gap_reduction"] = d.gapReduction();
  j["gap_before"] = gapJson(d.baseline.quality);
  j["gap_after"] = gapJson(d.final.quality);
  j["window_residuals"] = nlohmann::json::array();
  for (const WindowResidual& w : d.windowResiduals)
    j["window_residuals"].push_back({{"from_s", w.window.from_s},
                                     {"to_s", w.window.to_s},
                                     {"mean_abs_before_N", w.meanAbsBefore_N},
                                     {"mean_abs_after_N", w.meanAbsAfter_N}});
  j["explanation"] = d.explanation;
  j["capacity_before_N"] = d.baseline.capacity();
  j["capacity_after_N"] = d.final.capacity();
  // The split matters as much as the total: a missing effect can leave R_o right for the wrong reason.
  j["shaft_before_N"] = d.baseline.shaftCapacity();
  j["toe_before_N"] = d.baseline.toeCapacity();
  j["shaft_after_N"] = d.final.shaftCapacity();
  j["toe_after_N"] = d.final.toeCapacity();
  j["effective_samples"] = d.effectiveSamples;
  j["zero_line_bound_mps2"] = d.zeroLineBound_mps2;
  if (curves)
    j["curves"] = {{"t_s", vec(d.t)},
                   {"measured_force_N", vec(d.measuredForce)},
                   {"baseline_force_N", vec(d.baselineForce)},
                   {"final_force_N", vec(d.finalForce)}};
  return j;
}

}  // namespace dm

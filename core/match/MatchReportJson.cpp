#include "match/MatchReportJson.h"

#include <array>
#include <cmath>

#include "common/JsonNumber.h"

namespace dm {

nlohmann::json matchReportToJson(const MatchReport& r, const BlowSignals& blow) {
  const Solution& s = r.solution;
  nlohmann::json j;
  j["method"] = toString(r.method);
  j["pile_model"] = toString(r.solution.pileModel);
  j["status"] = r.statusMessage;
  j["termination"] = toString(r.status);
  j["precompression_N"] = blow.precompression_N;
  j["impact_time_s"] = blow.impactTime_s;
  j["t_max_velocity_s"] = blow.tMaxVelocity_s;
  j["two_L_over_c_s"] = blow.twoLoverC();
  j["impedance_Nspm"] = blow.impedance_Nspm;
  j["shear_total_N"] = s.shearTotal();
  j["toe_N"] = s.toe();
  j["shaft_N"] = s.shaft();
  j["capacity_N"] = s.capacity();
  j["toe_capacity_N"] = s.toeCapacity();
  j["shaft_capacity_N"] = s.shaftCapacity();
  // A range is known where near-equivalent matches were searched (capacity range > 0); null otherwise
  // (e.g. a fit stopped by its time limit).
  const bool known = s.capacityRange_N[1] > 0.0;
  const auto range = [&](const std::array<double, 2>& lohi) {
    return known ? nlohmann::json{lohi[0], lohi[1]} : nlohmann::json(nullptr);
  };
  j["capacity_range_N"] = range(s.capacityRange_N);
  j["toe_range_N"] = range(s.toeRange_N);
  j["shaft_range_N"] = range(s.shaftRange_N);
  j["max_damping_N"] = s.maxDamping_N;
  j["match_quality"] = s.quality.quality;
  j["E1_N"] = s.quality.e1;
  j["E2_N"] = s.quality.e2;
  j["E3_N"] = s.quality.e3;
  j["CR1_N"] = s.quality.cr1;
  j["CR2_N"] = s.quality.cr2;
  j["CR3_N"] = s.quality.cr3;
  nlohmann::json elements = nlohmann::json::array();
  for (int e = 0; e < s.soil.size(); ++e) {
    elements.push_back({{"index", e + 1},
                        {"depth_m", r.elementDepth_m.at(static_cast<std::size_t>(e))},
                        {"depth_top_m", r.elementTopDepth_m.size() == r.elementDepth_m.size()
                                            ? r.elementTopDepth_m.at(static_cast<std::size_t>(e))
                                            : r.elementDepth_m.at(static_cast<std::size_t>(e))},
                        {"S0_N", s.soil.ultimate_N(e)},
                        {"quake_m", s.soil.quake_m(e)},
                        {"damping_Nspm", s.soil.damping_Nspm(e)}});
  }
  j["elements_detail"] = elements;
  j["phase"] = {{"I_N", jsonNumber(r.phases.phaseI_N)},
                {"II_N", jsonNumber(r.phases.phaseII_N)},
                {"IIA_N", jsonNumber(r.phases.phaseIIA_N)},
                {"III_shear_N", jsonNumber(r.phases.phaseIII_shear_N)},
                {"III_max_damping_N", jsonNumber(r.phases.phaseIII_maxDamping_N)},
                {"case_rsp_N", jsonNumber(r.phases.caseRsp_N)}};
  nlohmann::json curve = nlohmann::json::array();
  const Eigen::MatrixX2d c = r.staticCurve.points.empty() ? Eigen::MatrixX2d(0, 2) : r.staticCurve.curve();
  for (Eigen::Index k = 0; k < c.rows(); ++k) curve.push_back({c(k, 0), c(k, 1)});
  j["static_curve"] = curve;
  j["max_top_displacement_m"] = r.maxTopDisplacement_m;
  if (!r.effects.empty()) {  // model effects by hand (MatchRequest::effects), as held or fitted
    nlohmann::json effects = nlohmann::json::array();
    for (const ModelEffect& e : r.effects.effects()) {
      nlohmann::json p = nlohmann::json::object();
      const EffectInfo& info = effectInfo(e.kind);
      for (std::size_t k = 0; k < info.parameters.size(); ++k) p[info.parameters[k].name] = e.values.at(k);
      effects.push_back({{"name", info.name}, {"parameters", p}});
    }
    j["effects"] = effects;
  }
  if (r.rsa) {  // residual stress analysis (MatchRequest::rsa)
    const RsaReport& a = *r.rsa;
    std::vector<double> perElement(a.state.elementForce_N.data(),
                                   a.state.elementForce_N.data() + a.state.elementForce_N.size());
    j["rsa"] = {
        {"converged", a.converged},
        {"message", a.message},
        {"matches", a.matches},
        {"iterations", a.state.blows},
        {"state_converged", a.state.converged()},
        {"state_message", a.state.message},
        {"tolerance_N", a.state.tolerance_N},
        {"change_between_matches_N", a.changeBetweenMatches_N},
        {"residual_element_N", perElement},
        {"residual_toe_N", a.state.toeForce_N},
        {"residual_skin_N", a.state.skinForce_N},
        {"rho_equivalent", a.rhoEquivalent},
        {"without", {{"capacity_N", a.capacityWithout_N}, {"toe_N", a.toeWithout_N}, {"shaft_N", a.shaftWithout_N}}},
        {"with", {{"capacity_N", a.capacityWith_N}, {"toe_N", a.toeWith_N}, {"shaft_N", a.shaftWith_N}}}};
  }
  j["iterations"] = r.iterations;
  j["runtime_s"] = r.runtime_s;
  return j;
}

}  // namespace dm

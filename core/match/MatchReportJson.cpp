#include "match/MatchReportJson.h"

#include <array>
#include <cmath>

#include "common/JsonNumber.h"
#include "match/SolutionReport.h"
#include "statics/ResultsTable.h"

namespace dm {

namespace {
//! [[load_N, displacement of mesh point \p point (the last for -1)], ...] of \p c.
nlohmann::json curveJson(const StaticCurve& c, int point) {
  nlohmann::json out = nlohmann::json::array();
  for (const StaticPoint& p : c.points) {
    const Eigen::Index i = point < 0 ? p.displacement_m.size() - 1 : point;
    out.push_back({p.load_N, p.displacement_m.size() ? p.displacement_m(i) : p.topDisplacement_m});
  }
  return out;
}

nlohmann::json extremaJson(const PileExtrema& x) {
  nlohmann::json rows = nlohmann::json::array();
  const Eigen::VectorXd cs = x.empty() ? Eigen::VectorXd() : x.maxCompressionStress();
  const Eigen::VectorXd ts = x.empty() ? Eigen::VectorXd() : x.maxTensionStress();
  for (int s = 0; s < x.size(); ++s)
    rows.push_back({{"depth_m", x.depth()(s)},
                    {"max_compression_N", x.maxCompression()(s)},
                    {"max_tension_N", x.maxTension()(s)},
                    {"max_compression_Pa", cs(s)},
                    {"max_tension_Pa", ts(s)},
                    {"max_velocity_mps", x.maxVelocity()(s)},
                    {"max_displacement_m", x.maxDisplacement()(s)},
                    {"max_energy_J", x.maxEnergy()(s)}});
  return rows;
}

nlohmann::json peaksJson(const PileExtrema& x) {
  if (x.empty()) return nullptr;
  const auto peak = [](const PileExtrema::Peak& p) {
    return nlohmann::json{{"value", p.value}, {"depth_m", p.depth_m}, {"time_s", p.time_s}};
  };
  return {{"compression_N", peak(x.peakCompression())},
          {"tension_N", peak(x.peakTension())},
          {"compression_Pa", peak(x.peakCompressionStress())},
          {"tension_Pa", peak(x.peakTensionStress())},
          {"velocity_mps", peak(x.peakVelocity())},
          {"displacement_m", peak(x.peakDisplacement())},
          {"energy_J", peak(x.peakEnergy())}};
}

nlohmann::json positiveOrNull(double v) { return v > 0.0 ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json resultsTableJson(const ResultsTable& table) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ResultsTable::Row& r : table.rows())
    rows.push_back({{"index", r.index},
                    {"toe", r.toe},
                    {"depth_top_m", r.depthTop_m},
                    {"depth_m", r.depth_m},
                    {"Ru_N", r.ultimate_N},
                    {"pile_force_N", r.pileForce_N},
                    {"sum_Ru_N", r.runningSum_N},
                    {"unit_resistance_Npm", jsonNumber(r.perLength_Npm)},
                    {"unit_resistance_Pa", jsonNumber(r.perArea_Pa)},
                    {"smith_damping_spm", jsonNumber(r.smithDamping_spm)},
                    {"quake_m", r.quake_m},
                    {"damping_Nspm", r.damping_Nspm}});
  const ResultsTable::Totals& t = table.totals();
  return {{"elements", rows},
          {"totals",
           {{"Ru_N", t.ultimate_N},
            {"Rs_N", t.shaft_N},
            {"Rb_N", t.toe_N},
            {"smith_damping_shaft_spm", jsonNumber(t.smithShaft_spm)},
            {"smith_damping_toe_spm", jsonNumber(t.smithToe_spm)},
            {"case_damping_shaft", t.caseShaft},
            {"case_damping_toe", t.caseToe},
            {"case_damping_total", t.caseTotal},
            {"quake_shaft_m", jsonNumber(t.quakeShaft_m)},
            {"quake_toe_m", t.quakeToe_m},
            {"max_displacement_m", t.maxDisplacement_m},
            {"final_displacement_m", t.finalDisplacement_m}}},
          {"perimeter_m", positiveOrNull(table.params().perimeter_m)},  // 0: not known
          {"toe_area_m2", positiveOrNull(table.params().toeArea_m2)}};
}
}  // namespace

nlohmann::json matchReportToJson(const MatchReport& r, const BlowSignals& blow, const ResultsTableParams& table) {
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
  j["final_top_displacement_m"] = r.finalTopDisplacement_m;
  j["static_toe_curve"] = curveJson(r.staticCurve, -1);
  j["uplift_curve"] = curveJson(r.upliftCurve, 0);
  j["uplift_toe_curve"] = curveJson(r.upliftCurve, -1);
  j["tension_ratio"] = r.tensionRatio;
  j["extrema"] = extremaJson(r.extrema);
  j["extrema_peaks"] = peaksJson(r.extrema);
  j["results_table"] = s.soil.size() >= 2 && r.elementDepth_m.size() == static_cast<std::size_t>(s.soil.size())
                           ? resultsTableJson(resultsTableOf(r, blow, table))
                           : nlohmann::json(nullptr);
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

// deltamatch-cli match RECORD [--method auto|thesis] [--elements N] [--pile-model characteristics|lumped] [--json OUT]
// [--load-test FILE] [--zero-line none|velocity_zero_at_end|final_set] [--set-mm S | --set-in S]
// [--strain-zero-after-blow] [--force-calibration F1,F2] [--motion-calibration A1,A2]
// [--lumped-masses M] [--embedment-m E | --embedment-ft E]
//                          [--effect NAME[:PARAM=VALUE,...]]... [--fit-effects] [--rsa] [--time-limit-s T]
//                          [--match-csv FILE] [--resistance-csv FILE] [--results-csv FILE] [--units si|us]
//                          [--tension-ratio R] [--perimeter-m P | --perimeter-ft P]

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "ConditioningOptions.h"
#include "PileModelOptions.h"
#include "diagnose/ModelEffects.h"
#include "match/BlowMatcher.h"
#include "match/LoadTestCorrelation.h"
#include "match/MatchReportJson.h"
#include "match/SolutionReport.h"
#include "match/SolutionSignals.h"
#include "quality/MatchDataQuality.h"
#include "record/Conditioning.h"
#include "record/ConditioningJson.h"
#include "record/RecordReader.h"
#include "report/MatchDataCsv.h"
#include "report/ResistanceTableCsv.h"
#include "statics/FieldLoadTestReader.h"
#include "statics/ResultsTableCsv.h"
#include "units/Units.h"

namespace dm::cli {

namespace {
void printSummary(const std::string& file, const MatchReport& r, const MatchDataQuality& dq) {
  const Solution& s = r.solution;
  // A failing record still matches, but its verdict comes first and stays on the capacity line.
  if (dq.report.overall() == QualityStatus::Fail) {
    std::printf("%s: DATA QUALITY FAIL - the capacity below is not reliable\n", file.c_str());
    for (const std::string& w : dq.warnings) std::printf("  %s\n", w.c_str());
  }
  std::printf("%s: method %s, %d elements, %s pile model\n", file.c_str(), toString(r.method), s.soil.size(),
              toString(s.pileModel));
  if (Solution::knownRange(s.capacityRange_N))
    std::printf("  capacity R_o = %.1f kN  (range %.1f .. %.1f kN; S_p = %.1f kN); %s\n", s.capacity() / 1e3,
                s.capacityRange_N[0] / 1e3, s.capacityRange_N[1] / 1e3, s.precompression_N / 1e3,
                dq.capacityNote().c_str());
  else
    std::printf("  capacity R_o = %.1f kN  (range not known; S_p = %.1f kN); %s\n", s.capacity() / 1e3,
                s.precompression_N / 1e3, dq.capacityNote().c_str());
  std::printf("  shear S_o = %.1f kN: shaft %.1f kN, toe %.1f kN; max damping %.1f kN\n", s.shearTotal() / 1e3,
              s.shaft() / 1e3, s.toe() / 1e3, s.maxDamping_N / 1e3);
  std::printf("  match quality %.4f; E1 %.1f (CR1 %.1f), E2 %.1f (CR2 %.1f), E3 %.1f (CR3 %.1f) kN\n",
              s.quality.quality, s.quality.e1 / 1e3, s.quality.cr1 / 1e3, s.quality.e2 / 1e3, s.quality.cr2 / 1e3,
              s.quality.e3 / 1e3, s.quality.cr3 / 1e3);
  std::printf("  %s; %d iterations, %.2f s\n", r.statusMessage.c_str(), r.iterations, r.runtime_s);
  if (dq.report.overall() == QualityStatus::Warn)
    for (const std::string& w : dq.warnings) std::printf("  warning: %s\n", w.c_str());
}
}  // namespace

// "toe_gap:g=0.002" or "smith_damping": a catalogue effect with SI values for all its parameters.
ModelEffect parseEffectOption(const std::string& text) {
  const std::size_t colon = text.find(':');
  ModelEffect e;
  try {
    e.kind = parseEffectKind(text.substr(0, colon));
  } catch (const std::invalid_argument& ex) {
    throw InputError(std::string("--effect: ") + ex.what());
  }
  const EffectInfo& info = effectInfo(e.kind);
  e.values.assign(info.parameters.size(), std::nan(""));
  std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const std::size_t eq = item.find('=');
    bool found = false;
    for (std::size_t k = 0; k < info.parameters.size() && eq != std::string::npos; ++k) {
      if (info.parameters[k].name != item.substr(0, eq)) continue;
      try {
        e.values[k] = std::stod(item.substr(eq + 1));
      } catch (const std::exception&) {
        throw InputError("--effect " + info.name + ": '" + item + "' is not PARAM=NUMBER");
      }
      found = true;
    }
    if (!found) throw InputError("--effect " + info.name + ": unknown parameter in '" + item + "'");
  }
  for (std::size_t k = 0; k < info.parameters.size(); ++k)
    if (std::isnan(e.values[k]))
      throw InputError("--effect " + info.name + ": missing " + info.parameters[k].name + "=VALUE (" +
                       (info.parameters[k].unit.empty() ? "dimensionless" : info.parameters[k].unit) + ")");
  return e;
}

void registerMatch(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("match", "Signal matching of one blow (auto: bounded least squares; thesis: App. A3.6)");
  auto record = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>("auto");
  auto elements = std::make_shared<int>(10);
  auto json = std::make_shared<std::string>();
  auto loadTest = std::make_shared<std::string>();
  auto effects = std::make_shared<std::vector<std::string>>();
  auto fitEffects = std::make_shared<bool>(false);
  auto rsa = std::make_shared<bool>(false);
  auto timeLimit = std::make_shared<double>(OptimizerParams{}.timeLimit_s);
  auto pileModel = std::make_shared<std::string>("characteristics");
  auto conditioning = std::make_shared<ConditioningOptions>();
  auto pileOptions = std::make_shared<PileModelOptions>();
  auto matchCsv = std::make_shared<std::string>();
  auto resistanceCsv = std::make_shared<std::string>();
  auto tensionRatio = std::make_shared<double>(1.0);
  auto resultsCsv = std::make_shared<std::string>();
  auto unitsText = std::make_shared<std::string>("si");
  auto perimeterM = std::make_shared<double>(0.0);
  auto perimeterFt = std::make_shared<double>(0.0);
  cmd->add_option("RECORD", *record, "deltamatch-record CSV")->required();
  cmd->add_option("--method", *method, "auto (default) or thesis")->check(CLI::IsMember({"auto", "thesis"}));
  cmd->add_option("--elements", *elements, "number of soil elements N (default 10)")->check(CLI::Range(3, 200));
  cmd->add_option("--json", *json, "write the result as JSON (keys in README)");
  cmd->add_option("--pile-model", *pileModel, "characteristics (default: no numerical dispersion) or lumped (App. A1)")
      ->check(CLI::IsMember({"characteristics", "lumped"}));
  pileOptions->addTo(cmd);
  cmd->add_option("--load-test", *loadTest,
                  "field static load test (deltamatch-loadtest CSV): adds R_d and the bounds of (3.4)");
  cmd->add_option("--effect", *effects,
                  "add a model effect by hand, e.g. toe_gap:g=0.002 (SI values; repeatable; method auto)");
  cmd->add_flag("--fit-effects", *fitEffects, "fit the --effect parameters with the soil (else they are held)");
  cmd->add_option("--time-limit-s", *timeLimit,
                  "wall-clock limit of each optimizer fit, s (default 60; a fit stopped by it is reported so)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--rsa", *rsa,
                "residual stress analysis: the blow starts from the residual state of the soil model (the blow "
                "repeated until the residual forces change by < 0.5 % of R_o, at most 10 blows); method auto");
  cmd->add_option("--match-csv", *matchCsv,
                  "write the match data as CSV: t, F measured and computed, Zv and WU measured and computed");
  cmd->add_option("--resistance-csv", *resistanceCsv,
                  "write the resistance table as CSV: element, depth, S0, quake, damping d, Smith J, max S, max D");
  cmd->add_option("--tension-ratio", *tensionRatio,
                  "simulated uplift test: tension / compression skin resistance (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--results-csv", *resultsCsv, "write the standard results table as CSV (header row with units)");
  cmd->add_option("--units,--csv-units", *unitsText,
                  "units of the CSV files: si (default: ms, kN, m, mm, kN s/m) or us (ms, kip, ft, in, kip s/ft)")
      ->check(CLI::IsMember({"si", "us"}));
  auto* pm = cmd->add_option("--perimeter-m", *perimeterM, "shaft perimeter in m, for the unit resistance per area")
                 ->check(CLI::PositiveNumber);
  cmd->add_option("--perimeter-ft", *perimeterFt, "shaft perimeter in ft")->check(CLI::PositiveNumber)->excludes(pm);
  conditioning->addTo(cmd);
  cmd->callback([=] {
    const Record rec = RecordReader().readFile(*record);
    ScreenOptions screenOptions;
    screenOptions.conditioning = conditioning->params();
    screenOptions.finalSet_m = conditioning->finalSet_m();
    BlowSignals blow;
    try {
      blow = condition(rec, screenOptions.conditioning);
    } catch (const std::invalid_argument& e) {
      throw InputError(*record + ": " + e.what());
    }
    // Read the load test before matching: a bad file stops the command before any work (exit 2).
    std::optional<LoadTestCurve> test;
    if (!loadTest->empty()) test = FieldLoadTestReader().readFile(*loadTest);
    MatchRequest req;
    req.method = parseMatchMethod(*method);
    req.elements = *elements;
    req.pileModel = parsePileModelKind(*pileModel);
    pileOptions->applyTo(req);
    for (const std::string& e : *effects) req.effects.add(parseEffectOption(e));
    if (!req.effects.empty() && req.method != MatchMethod::Auto) throw InputError("--effect needs --method auto");
    if (req.embedment_m && !req.effects.empty())
      throw InputError("--embedment-m/-ft does not combine with --effect yet");
    req.fitEffects = *fitEffects && !req.effects.empty();  // --fit-effects alone fits nothing
    req.optimizer.timeLimit_s = *timeLimit;
    req.rsa = *rsa;
    if (req.rsa && req.method != MatchMethod::Auto) throw InputError("--rsa needs --method auto");
    if (req.rsa && req.effects.has(EffectKind::ResidualForce))
      throw InputError("--rsa finds the residual forces itself: it does not combine with --effect residual_force");
    try {
      for (const ModelEffect& e : req.effects.effects()) e.validate(blow.pile.length());
    } catch (const std::invalid_argument& ex) {
      throw InputError(std::string("--effect: ") + ex.what());
    }
    req.tensionRatio = *tensionRatio;
    ResultsTableParams tableParams;
    tableParams.perimeter_m = *perimeterFt > 0.0 ? *perimeterFt * units::ft : *perimeterM;
    MatchReport rep = matchBlow(blow, req);
    if (!rep.effects.empty()) rep.statusMessage = std::string("auto with ") + rep.effects.describe();
    const MatchDataQuality dq = MatchDataQuality::assess(rec, blow, rep.solution, req.elements, {}, screenOptions);
    printSummary(*record, rep, dq);
    if (rep.rsa) {
      const RsaReport& a = *rep.rsa;
      std::printf("  RSA: %s\n", a.message.c_str());
      std::printf("  RSA residual forces: toe %.1f kN (rho = %.2f of the toe), skin %.1f kN; per element (kN):",
                  a.state.toeForce_N / 1e3, a.rhoEquivalent, a.state.skinForce_N / 1e3);
      for (Eigen::Index e = 0; e < a.state.elementForce_N.size(); ++e)
        std::printf(" %.1f", a.state.elementForce_N(e) / 1e3);
      std::printf(
          "\n  without RSA: R_o %.1f kN, toe %.1f kN, shaft %.1f kN; with RSA: R_o %.1f kN, toe %.1f kN, shaft %.1f "
          "kN\n",
          a.capacityWithout_N / 1e3, a.toeWithout_N / 1e3, a.shaftWithout_N / 1e3, a.capacityWith_N / 1e3,
          a.toeWith_N / 1e3, a.shaftWith_N / 1e3);
    }
    if (hasDriftCorrections(screenOptions.conditioning))
      std::printf("  conditioning: %s\n", describeDriftCorrections(screenOptions.conditioning, blow).c_str());
    std::optional<CorrelationResult> corr;
    if (test) {
      corr = correlateWithLoadTest(rep, blow, *test);
      std::printf(
          "  max d_A %.2f mm; R_d %s; (3.4) bounds %.2f .. %.2f mm\n", corr->maxDynamicDisplacement_m * 1e3,
          corr->rd_N ? (std::to_string(std::lround(*corr->rd_N / 1e3)) + " kN").c_str() : "outside the load test",
          corr->lowerDisplacement_m * 1e3, corr->upperDisplacement_m * 1e3);
    }
    if (!json->empty()) {
      nlohmann::json j = matchReportToJson(rep, blow, tableParams);
      j["data_quality"] = dq.toJson();
      j["conditioning"] = conditioningToJson(screenOptions.conditioning, blow);
      j["warnings"] = dq.warnings;
      if (corr) {
        auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
        j["correlation"] = {{"load_test", *loadTest},
                            {"max_dynamic_displacement_m", corr->maxDynamicDisplacement_m},
                            {"R_d_N", opt(corr->rd_N)},
                            {"lower_displacement_m", corr->lowerDisplacement_m},
                            {"upper_displacement_m", corr->upperDisplacement_m},
                            {"R_d_lower_N", opt(corr->rdLower_N)},
                            {"R_d_upper_N", opt(corr->rdUpper_N)},
                            {"within_bounds", corr->withinBounds()}};
      }
      j["record"] = *record;
      j["name"] = rec.name;
      j["blow"] = rec.blow;
      writeFileAtomically(*json, j.dump(2) + "\n");
      std::cout << "wrote " << *json << "\n";
    }
    if (!matchCsv->empty() || !resistanceCsv->empty()) {
      // The final analysis of the solution, as the report and the GUI's exports take it.
      ForwardModelParams fp = forwardParamsOf(rep.solution);
      fp.elements = req.elements;
      const SolutionSignals sig = simulateSolution(blow, rep.solution, fp);
      const units::System system = units::parseSystem(*unitsText);
      if (!matchCsv->empty()) {
        std::ostringstream text;
        MatchDataCsv::write(text, sig, system);
        writeFileAtomically(*matchCsv, text.str());
        std::cout << "wrote " << *matchCsv << "\n";
      }
      if (!resistanceCsv->empty()) {
        std::ostringstream text;
        ResistanceTableCsv::write(text, rep.solution, sig, system);
        writeFileAtomically(*resistanceCsv, text.str());
        std::cout << "wrote " << *resistanceCsv << "\n";
      }
    }
    if (!resultsCsv->empty()) {
      writeResultsTableCsvFile(*resultsCsv, resultsTableOf(rep, blow, tableParams), units::parseSystem(*unitsText));
      std::cout << "wrote " << *resultsCsv << "\n";
    }
  });
}

}  // namespace dm::cli

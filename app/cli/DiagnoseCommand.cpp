// deltamatch-cli diagnose RECORD [--json OUT] [--elements N] [--pile-model M] [--units si|us] [--curves] [--candidates
// LIST|all]

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "CliCommands.h"
#include "diagnose/Diagnoser.h"
#include "diagnose/DiagnosisJson.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "units/Units.h"

namespace dm::cli {

namespace {
void printSummary(const std::string& file, const Diagnosis& d, units::System sys) {
  const bool us = sys == units::System::US;
  const double f = us ? units::kip : 1000.0;
  const char* fu = us ? "kip" : "kN";
  std::printf("%s: baseline match quality %.4f, %zu disagreement window(s)\n", file.c_str(), d.baselineQuality(),
              d.windows.size());
  for (const DisagreementWindow& w : d.windows)
    std::printf("  %6.2f-%6.2f ms  mean error %8.1f %s  %s\n", w.from_s * 1e3, w.to_s * 1e3, w.meanError_N / f, fu,
                w.meaning.c_str());
  for (std::size_t r = 0; r < d.rounds.size(); ++r) {
    std::printf("  round %zu:\n", r + 1);
    for (const CandidateResult& c : d.rounds[r].candidates) {
      std::printf("    %-18s score %8.1f  removes %5.1f %% of the gap", toString(c.effect.kind), c.score,
                  100.0 * c.roundImprovement);
      if (std::isfinite(c.zeroLineScore))
        std::printf("; with the zero line fitted: score %.1f, %.1f %%", c.zeroLineScore, 100.0 * c.zeroLineImprovement);
      std::printf("%s\n", c.significant ? "  (significant)" : "");
    }
  }
  std::printf("  chosen: %s\n", d.chosen.describe().c_str());
  std::printf("  match quality %.4f -> %.4f (gap reduction %.0f %%); capacity %.1f -> %.1f %s\n", d.baselineQuality(),
              d.finalQuality(), 100.0 * d.gapReduction(), d.baseline.capacity() / f, d.final.capacity() / f, fu);
  std::printf("  shaft %.1f -> %.1f %s, toe %.1f -> %.1f %s\n", d.baseline.shaftCapacity() / f,
              d.final.shaftCapacity() / f, fu, d.baseline.toeCapacity() / f, d.final.toeCapacity() / f, fu);
  std::printf("  %s\n", d.explanation.c_str());
}
}  // namespace

void registerDiagnose(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "diagnose", "Find where the best match disagrees with the measurement and which model effect is missing");
  auto record = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  auto elements = std::make_shared<int>(10);
  auto unitsText = std::make_shared<std::string>("si");
  auto curves = std::make_shared<bool>(false);
  auto candidates = std::make_shared<std::string>();
  auto pileModel = std::make_shared<std::string>("characteristics");  // DiagnoseParams' default, see there
  cmd->add_option("RECORD", *record, "deltamatch-record CSV")->required();
  cmd->add_option("--json", *json, "write the diagnosis as JSON (keys in README)");
  cmd->add_option("--elements", *elements, "number of soil elements N (default 10)")->check(CLI::Range(3, 100));
  cmd->add_option("--units", *unitsText, "units of the printed summary: si (default) or us");
  cmd->add_option("--pile-model", *pileModel,
                  "characteristics (default, 48 cells over L/c) or lumped (App. A1, 60 masses)")
      ->check(CLI::IsMember({"characteristics", "lumped"}));
  cmd->add_flag("--curves", *curves, "add the overlay curves (measured, baseline, final force) to the JSON");
  cmd->add_option("--candidates", *candidates,
                  "effects to screen, comma-separated catalogue names, or 'all' (default: all but smith_damping)");
  cmd->callback([=] {
    units::System sys = units::System::SI;
    try {
      sys = units::parseSystem(*unitsText);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--units: ") + e.what());
    }
    const Record rec = RecordReader().readFile(*record);
    const BlowSignals blow = condition(rec);
    DiagnoseParams p;
    p.elements = *elements;
    p.pileModel = parsePileModelKind(*pileModel);
    p.units = sys;
    if (*candidates == "all") {
      for (const EffectInfo& e : effectCatalogue()) p.candidates.push_back(e.kind);
    } else if (!candidates->empty()) {
      std::size_t pos = 0;
      while (pos <= candidates->size()) {
        const std::size_t comma = candidates->find(',', pos);
        const std::string name = candidates->substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        try {
          p.candidates.push_back(parseEffectKind(name));
        } catch (const std::invalid_argument& e) {
          throw InputError(std::string("--candidates: ") + e.what());
        }
        if (comma == std::string::npos) break;
        pos = comma + 1;
      }
    }
    const Diagnosis d = diagnose(blow, p);
    printSummary(*record, d, sys);
    if (!json->empty()) {
      nlohmann::json j = diagnosisToJson(d, *curves);
      j["record"] = *record;
      j["name"] = rec.name;
      j["blow"] = rec.blow;
      writeFileAtomically(*json, j.dump(2) + "\n");
      std::cout << "wrote " << *json << "\n";
    }
  });
}

}  // namespace dm::cli

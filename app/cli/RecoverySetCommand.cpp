// recovery-set --out DIR [--seed S] [--count N] [--pile-model lumped|characteristics] [--elements N]:
// the seeded blows of the recovery study (core/synth/RecoverySet). Writes models/rsNN.json, rsNN.csv and
// rsNN.truth.json; each record is generated from the written model file, as `simulate` does.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "CliCommands.h"
#include "record/RecordWriter.h"
#include "synth/RecordGenerator.h"
#include "synth/RecoverySet.h"
#include "units/Units.h"

namespace dm::cli {

void registerRecoverySet(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto params = std::make_shared<RecoverySetParams>();
  auto pileModel = std::make_shared<std::string>("lumped");
  CLI::App* cmd = app.add_subcommand("recovery-set", "Generate the seeded blows of the recovery study (data/recovery)");
  cmd->add_option("--out", *out, "output folder")->required();
  cmd->add_option("--seed", params->seed, "seed of the set (default 2026)");
  cmd->add_option("--count", params->count, "number of blows (default 24)")->check(CLI::Range(1, 1000));
  cmd->add_option("--pile-model", *pileModel, "the generator's pile model: lumped (default) or characteristics")
      ->check(CLI::IsMember({"lumped", "characteristics"}));
  cmd->add_option("--elements", params->elements, "generator soil elements (default 300)")->check(CLI::Range(60, 1000));
  cmd->callback([=] {
    params->pileModel = parsePileModelKind(*pileModel);
    std::filesystem::create_directories(std::filesystem::path(*out) / "models");
    const std::vector<nlohmann::json> models = recoverySetModels(*params);
    for (std::size_t i = 0; i < models.size(); ++i) {
      char stem[32];
      std::snprintf(stem, sizeof stem, "rs%02zu", i + 1);
      const std::string modelPath = *out + "/models/" + stem + ".json";
      writeFileAtomically(modelPath, models[i].dump(2) + "\n");
      const SynthResult r = RecordGenerator(SynthModel::fromFile(modelPath)).generate();
      RecordWriter(r.record.sourceUnits).writeFile(r.record, *out + "/" + stem + ".csv");
      r.truth.writeFile(*out + "/" + stem + ".truth.json");
      std::printf("%s: %s, L %.1f m, R_o %.0f kN (toe %.0f kN), %s\n", stem, r.record.name.c_str(),
                  r.truth.pile.length(), r.truth.capacity_N() / units::kN, r.truth.toeUltimate_N / units::kN,
                  toString(params->pileModel));
    }
  });
}

}  // namespace dm::cli

// simulate MODEL.json --out RECORD.csv [--truth TRUTH.json] [--blows N]: a seeded synthetic blow (core/synth), or
// a sequence of N blows on one pile, each from the rest state of the one before (RSA; RECORD_b1.csv ...).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "record/RecordWriter.h"
#include "synth/RecordGenerator.h"

namespace dm::cli {

namespace {
struct SimulateOptions {
  std::string model;
  std::string out;
  std::string truth;
  int blows = 0;
};

// "dir/name.csv" -> "dir/name_b3.csv" (the extension kept).
std::string blowPath(const std::string& path, int b) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string tag = "_b" + std::to_string(b);
  return ext ? path.substr(0, dot) + tag + path.substr(dot) : path + tag;
}
}  // namespace

void registerSimulate(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Generate a synthetic record (and its truth) from a model JSON");
  cmd->add_option("model", opts->model, "Model JSON (schema in data/README.md)")->required();
  cmd->add_option("--out", opts->out, "Record file to write (deltamatch-record CSV)")->required();
  cmd->add_option("--truth", opts->truth, "Truth JSON to write (soil, capacity, impact time, ...)");
  cmd->add_option("--blows", opts->blows,
                  "a sequence of N blows on one pile, each from the rest state of the one before; writes "
                  "RECORD_b1.csv .. and TRUTH_b1.json .. with the residual forces")
      ->check(CLI::Range(1, 100));
  cmd->callback([opts]() {
    SynthModel model;
    try {
      model = SynthModel::fromFile(opts->model);  // messages already name the file
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    if (opts->blows > 0) {
      std::vector<SynthResult> seq;
      try {
        seq = RecordGenerator(std::move(model)).generateSequence(opts->blows);
      } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
      }
      for (int b = 1; b <= opts->blows; ++b) {
        const SynthResult& r = seq[static_cast<std::size_t>(b - 1)];
        RecordWriter(r.record.sourceUnits).writeFile(r.record, blowPath(opts->out, b));
        if (!opts->truth.empty()) r.truth.writeFile(blowPath(opts->truth, b));
      }
      return;
    }
    const SynthResult result = RecordGenerator(std::move(model)).generate();
    RecordWriter(result.record.sourceUnits).writeFile(result.record, opts->out);
    if (!opts->truth.empty()) result.truth.writeFile(opts->truth);
  });
}

}  // namespace dm::cli

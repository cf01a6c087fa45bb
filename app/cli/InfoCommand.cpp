// deltamatch-cli info RECORD [--json OUT]: a short summary of one record after conditioning.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "quality/ChannelSignals.h"
#include "quality/PdaQuantities.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace dm::cli {

namespace {

struct InfoOptions {
  std::string record;
  std::string json;
};

void runInfo(const InfoOptions& opt) {
  const Record rec = RecordReader().readFile(opt.record);
  const BlowSignals sig = condition(rec);
  const bool accel = rec.motionKind == MotionKind::Acceleration;
  const double rate = rec.samplingRate();
  // Maxima of the conditioned (dynamic) signals, i.e. force after S_p is subtracted.
  const double maxF = sig.force.maxCoeff();
  const double maxV = sig.velocity.maxCoeff();

  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "record       %s%s%s\n"
                "channels     %zu force, %zu %s\n"
                "sampling     %.6g kHz, %d samples\n"
                "impact       %.6g ms (record time)\n"
                "S_p          %.6g kN\n"
                "t_m          %.6g ms after impact\n"
                "max F        %.6g kN (after S_p)\n"
                "max v        %.6g m/s\n"
                "2L/c         %.6g ms\n"
                "EA/c         %.6g kN s/m\n",
                opt.record.c_str(), rec.name.empty() ? "" : "  ", rec.name.c_str(), rec.force_N.size(),
                rec.motion.size(), accel ? "acceleration" : "velocity", rate * 1e-3, rec.sampleCount(),
                sig.impactTime_s * 1e3, sig.precompression_N * 1e-3, sig.tMaxVelocity_s * 1e3, maxF * 1e-3, maxV,
                sig.twoLoverC() * 1e3, sig.impedance_Nspm * 1e-3);
  std::cout << buf;

  if (!opt.json.empty()) {
    nlohmann::json j = {
        {"channels",
         {{"force", rec.force_N.size()},
          {"motion", rec.motion.size()},
          {"motion_kind", accel ? "acceleration" : "velocity"}}},
        {"sampling_hz", rate},
        {"impact_time_s", sig.impactTime_s},
        {"precompression_N", sig.precompression_N},
        {"t_max_velocity_s", sig.tMaxVelocity_s},
        {"max_force_N", maxF},
        {"max_velocity_mps", maxV},
        {"two_L_over_c_s", sig.twoLoverC()},
        {"impedance_Nspm", sig.impedance_Nspm},
    };
    // The standard per-blow quantities (issue #15), with the default J_c of check.
    const ChannelSignals channels = ChannelSignals::of(rec, sig);
    j["quantities"] = PdaQuantities::compute(sig, &channels).toJson();
    std::ofstream out(opt.json, std::ios::trunc);
    if (!out) throw InputError("cannot write '" + opt.json + "'");
    out << j.dump(2) << "\n";
    if (!out) throw InputError("writing '" + opt.json + "' failed");
  }
}

}  // namespace

void registerInfo(CLI::App& app) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Summarize a record: channels, impact, S_p, t_m, maxima, 2L/c, EA/c");
  cmd->add_option("RECORD", opt->record, "deltamatch-record CSV file")->required();
  cmd->add_option("--json", opt->json, "also write the summary as JSON to this file");
  cmd->callback([opt]() { runInfo(*opt); });
}

}  // namespace dm::cli

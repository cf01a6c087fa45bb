// deltamatch-cli check RECORD... [--json OUT] [--limits FILE] [--units si|us] [--strict] [--set-mm S]
// [--jc J] [--rated-energy-kJ E] and the conditioning options of ConditioningOptions.h: data-quality screening of field
// records (issue #15) and the PDA quantities of each blow. Exit 0 whatever the status; --strict exits 3 when any record
// fails; 2 on bad input.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "ConditioningOptions.h"
#include "quality/PdaQuantities.h"
#include "quality/QualityCheckText.h"
#include "quality/QualityScreen.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "units/Units.h"

namespace dm::cli {

namespace {

struct CheckOptions {
  std::vector<std::string> records;
  std::string json;
  std::string limits;
  std::string units = "si";
  bool strict = false;
  ConditioningOptions conditioning;
  double jc = kDefaultCaseDamping;
  std::optional<double> ratedEnergy_kJ;
};

//! \p text padded on the left to \p width columns (UTF-8: continuation bytes take no column).
std::string padLeft(const std::string& text, std::size_t width) {
  std::size_t columns = 0;
  for (const char ch : text)
    if ((static_cast<unsigned char>(ch) & 0xC0U) != 0x80U) ++columns;
  return columns >= width ? text : std::string(width - columns, ' ') + text;
}

void printQuantities(const PdaQuantities& q, bool us) {
  const double force = us ? units::kip : units::kN;
  const char* fu = us ? "kip" : "kN";
  const double len = us ? units::inch : 1e-3;
  const char* lu = us ? "in" : "mm";
  const double vel = us ? units::ft : 1.0;
  const char* vu = us ? "ft/s" : "m/s";
  const double energy = us ? units::kip * units::ft : units::kN;
  const char* eu = us ? "kip-ft" : "kJ";
  const double stress = us ? units::ksi : 1e6;
  const char* su = us ? "ksi" : "MPa";
  const auto opt = [&](const std::optional<double>& v) { return v ? *v / force : std::nan(""); };
  std::printf("  FMX %.4g %s  VMX %.4g %s  DMX %.4g %s  DFN %.4g %s  EMX %.4g %s", q.fmx_N / force, fu, q.vmx_mps / vel,
              vu, q.dmx_m / len, lu, q.dfn_m / len, lu, q.emx_J / energy, eu);
  if (q.etr) std::printf("  ETR %.3g", *q.etr);
  std::printf("\n  CSX %.4g %s  CSI %.4g %s  CSB %.4g %s  TSX %.4g %s  BTA %.3g", q.csx_Pa / stress, su,
              q.csi_Pa / stress, su, q.csb_Pa / stress, su, q.tsx_Pa / stress, su, q.bta);
  if (q.btaDepth_m) std::printf(" at %.3g %s", *q.btaDepth_m / (us ? units::ft : 1.0), us ? "ft" : "m");
  std::printf("\n  RSP %.4g %s  RMX %.4g %s (J_c %.2f)\n", opt(q.rsp_N), fu, opt(q.rmx_N), fu, q.caseDamping);
}

void runCheck(const CheckOptions& o) {
  units::System sys = units::System::SI;
  try {
    sys = units::parseSystem(o.units);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--units: ") + e.what());
  }
  const bool us = sys == units::System::US;
  const QualityScreen screen(o.limits.empty() ? QualityLimits{} : QualityLimits::fromFile(o.limits));
  ScreenOptions so;
  so.conditioning = o.conditioning.params();
  so.finalSet_m = o.conditioning.finalSet_m();
  PdaOptions po;
  po.caseDamping = o.jc;
  if (o.ratedEnergy_kJ) po.ratedEnergy_J = *o.ratedEnergy_kJ * 1e3;
  try {
    po.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }

  nlohmann::json all = nlohmann::json::array();
  QualityStatus worst = QualityStatus::Pass;
  for (const std::string& path : o.records) {
    const Record rec = RecordReader().readFile(path);
    BlowSignals blow;
    try {
      blow = condition(rec, so.conditioning);
    } catch (const std::invalid_argument& e) {
      throw InputError(path + ": " + e.what());
    }
    const QualityReport report = screen.screen(rec, blow, so);
    const ChannelSignals ch = ChannelSignals::of(rec, blow, so.conditioning);
    const PdaQuantities q = PdaQuantities::compute(blow, &ch, po);
    worst = worse(worst, report.overall());

    std::printf("%s%s%s: data quality %s\n", path.c_str(), rec.name.empty() ? "" : "  ", rec.name.c_str(),
                toString(report.overall()).c_str());
    for (const QualityCheck& c : report.checks()) {
      // Value and limit in one wording with the Data quality dock and the report (core QualityCheckText).
      std::printf("  %-16s %-4s %s  (limit %s)  %s\n", c.name.c_str(), toString(c.status).c_str(),
                  padLeft(checkValueText(c), 12).c_str(), checkLimitText(c).c_str(), c.message.c_str());
    }
    printQuantities(q, us);

    nlohmann::json j = report.toJson();
    j["record"] = path;
    j["quantities"] = q.toJson();
    all.push_back(j);
  }
  if (!o.json.empty()) {
    nlohmann::json out;
    if (all.size() == 1) {
      out = all.front();
    } else {
      out = {{"status", toString(worst)}, {"records", all}};
    }
    out["limits"] = screen.limits().toJson();
    writeFileAtomically(o.json, out.dump(2) + "\n");
  }
  if (o.strict && worst == QualityStatus::Fail) throw ExitStatus{3};
}

}  // namespace

void registerCheck(CLI::App& app) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check",
                                     "Data-quality screening of records (clipping, proportionality, bending, ...) and "
                                     "the PDA quantities FMX, VMX, EMX, CSX, TSX, BTA, RSP, RMX");
  cmd->add_option("RECORD", opt->records, "deltamatch-record CSV files")->required();
  cmd->add_option("--json", opt->json, "write status, checks and quantities as JSON to this file");
  cmd->add_option("--limits", opt->limits, "data-quality limits JSON (keys in README, defaults otherwise)");
  cmd->add_option("--units", opt->units, "units of the printed summary: si (default) or us");
  cmd->add_flag("--strict", opt->strict, "exit 3 when any record fails a check");
  opt->conditioning.addTo(cmd);  // --set-mm / --set-in: the final set, also checked against DFN
  cmd->add_option("--jc", opt->jc, "Case damping J_c of RSP and RMX (default 0.4, as match)");
  cmd->add_option("--rated-energy-kJ", opt->ratedEnergy_kJ, "rated hammer energy, kJ (gives ETR)");
  cmd->callback([opt]() { runCheck(*opt); });
}

}  // namespace dm::cli

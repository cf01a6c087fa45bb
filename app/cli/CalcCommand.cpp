// deltamatch-cli calc <calculator> [--option value ...] [--units si|us] [--json OUT]
// Field calculators of Ch. IV and App. B, rendered from their specs (core/calc/CalculatorSpec): one
// sub-command per spec, one option per spec input, one printed line and JSON key per output. Inputs and
// printed results are in the chosen unit system; JSON is always SI (keys carry the unit).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "calc/CalculatorInputError.h"
#include "calc/CalculatorSpec.h"
#include "calc/TimeValueLines.h"
#include "delta/DeltaCurves.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "units/DisplayUnit.h"
#include "units/Units.h"

namespace dm::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
//! The calculator whose inputs a deltamatch-record can give (positional RECORD).
const char* const kStressesId = "stresses";

//! One calculator sub-command: its spec, the parsed options and the output being built.
struct CalcContext {
  const CalculatorSpec* spec = nullptr;
  std::string unitsText = "si";
  std::string json;
  std::map<std::string, double> values;            // number options in display units, NaN if absent
  std::map<std::string, std::string> recordFiles;  // record options: CSV file, empty if absent
  std::string recordPath;                          // stresses: the deltamatch-record CSV, empty if absent
  nlohmann::json result = nlohmann::json::object();
  std::string text;  // printed by finish(), so a failing calculator prints nothing on stdout

  [[nodiscard]] units::System system() const { return units::parseSystem(unitsText); }
  [[nodiscard]] double factor(units::Quantity q) const { return units::DisplayUnit::of(q).factor(system()); }
  //! Adds the line "what  value unit" (display units) and records the SI value under \p key in the JSON result.
  void report(const std::string& what, const std::string& key, double siValue, units::Quantity q) {
    char line[256];
    const std::string unit = units::DisplayUnit::of(q).label(system());
    std::snprintf(line, sizeof(line), "  %-44s %12.6g%s%s\n", what.c_str(), siValue / factor(q),
                  unit.empty() ? "" : " ", unit.c_str());
    text += line;
    result[key] = siValue;
  }
  //! Adds a yes/no result line and records it as a JSON boolean.
  void note(const std::string& what, const std::string& key, bool value) {
    char line[256];
    std::snprintf(line, sizeof(line), "  %-44s %12s\n", what.c_str(), value ? "yes" : "no");
    text += line;
    result[key] = value;
  }
  void header() {
    text += spec->heading() + (system() == units::System::US ? " (US customary units)\n" : " (SI units)\n");
  }
  void finish() const {
    std::cout << text;
    if (json.empty()) return;
    nlohmann::json j = result;
    j["calculator"] = spec->id();
    writeFileAtomically(json, j.dump(2) + "\n");
    std::cout << "wrote " << json << "\n";
  }
};

//! "m | ft", or "-" for pure numbers.
std::string unitsOf(units::Quantity q) {
  const auto u = units::DisplayUnit::of(q);
  const std::string text = std::string(u.siLabel) + " | " + u.usLabel;
  return text == " | " ? "-" : text;
}

//! The option help of \p in: label, use, default in both systems, unit.
std::string optionHelp(const CalculatorInput& in) {
  std::string help = in.label + ": " + in.help;
  if (in.kind == CalculatorInput::Kind::Record) help += "; CSV file 'time_ms, value'";
  if (in.defaultSi) {
    const auto u = units::DisplayUnit::of(in.quantity);
    char text[160];
    std::snprintf(text, sizeof(text), "; default %.6g%s%s | %.6g%s%s", *in.defaultSi / u.siFactor,
                  *u.siLabel ? " " : "", u.siLabel, *in.defaultSi / u.usFactor, *u.usLabel ? " " : "", u.usLabel);
    help += text;
  }
  return help + " [" + unitsOf(in.quantity) + "]";
}

//! Reads a record input's CSV file: "time_ms, value" lines, the value in the display unit.
void readRecordFile(const std::string& path, double valueFactor, Eigen::VectorXd& t, Eigen::VectorXd& v) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read record '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  parseTimeValueLines(text.str(), valueFactor, "record '" + path + "'", t, v);
}

//! Linear interpolation of y(t) at tt; outside the record is an input error (the record is too short).
double interpolateAt(const Eigen::VectorXd& t, const Eigen::VectorXd& y, double tt) {
  if (t.size() < 2 || y.size() != t.size() || tt < t[0] || tt > t[t.size() - 1])
    throw InputError("calc stresses: the Measured Delta curve does not cover t = " + std::to_string(tt * 1e3) + " ms");
  const auto* it = std::upper_bound(t.data(), t.data() + t.size(), tt);
  const Eigen::Index i = std::min<Eigen::Index>(std::max<Eigen::Index>(it - t.data(), 1), t.size() - 1);
  const double w = (tt - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

//! stresses RECORD: the record gives every input but the depth (a uniform pile: the top segment's E, A, c),
//! and the two Measured Delta values are printed as they are taken from its Delta curve.
void stressInputsFromRecord(CalcContext& c, CalculatorValues& values) {
  for (const auto& in : c.spec->inputs())
    if (in.key != "depth" && values.has(in.key))
      throw InputError("calc stresses: --" + in.key + " comes from RECORD; give one or the other");
  if (!values.has("depth")) throw InputError("calc stresses: --depth is required with RECORD");
  const Record rec = RecordReader().readFile(c.recordPath);
  const BlowSignals blow = condition(rec);
  const MeasuredDelta md = measuredDelta(blow);
  const PileSegment& top = blow.pile.segmentAt(0.0);
  const double length = blow.pile.length(), wave = blow.pile.waveSpeedAtTop();
  const double depth = values.values().at("depth");
  if (depth < 0.0 || depth > length) throw InputError("calc stresses: --depth outside [0, L]");
  values.set("area", top.area_m2);
  values.set("modulus", top.modulus_Pa);
  values.set("wave-speed", wave);
  values.set("length", length);
  const double deltaTip = interpolateAt(md.t, md.delta, blow.tMaxVelocity_s + 2.0 * length / wave);
  const double deltaX = interpolateAt(md.t, md.delta, blow.tMaxVelocity_s + 2.0 * depth / wave);
  c.report("Delta(t_m + 2L/c)", "delta_tm_2L_N", deltaTip, units::Quantity::Force);
  values.set("delta-2l", deltaTip);
  // (4.12)/(4.13) take v_A from impact (t = 0) on.
  const Eigen::Index i0 = blow.impactIndex();
  values.setRecord("top-velocity", blow.t.tail(blow.t.size() - i0), blow.velocity.tail(blow.velocity.size() - i0));
  if (depth < length) {  // (4.13) holds for x < L only
    c.report("Delta(t_m + 2x/c)", "delta_tm_2x_N", deltaX, units::Quantity::Force);
    values.set("delta-2x", deltaX);
  }
}

void runCalculator(CalcContext& c) {
  const CalculatorSpec& spec = *c.spec;
  CalculatorValues values;
  for (const auto& in : spec.inputs()) {
    if (in.kind == CalculatorInput::Kind::Value) {
      const double v = c.values.at(in.key);
      if (!std::isnan(v)) values.set(in.key, v * c.factor(in.quantity));
    } else if (const std::string& file = c.recordFiles.at(in.key); !file.empty()) {
      Eigen::VectorXd t, y;
      readRecordFile(file, c.factor(in.quantity), t, y);
      values.setRecord(in.key, std::move(t), std::move(y));
    }
  }
  c.header();
  if (!c.recordPath.empty()) stressInputsFromRecord(c, values);
  std::vector<CalculatorResult> results;
  try {
    results = spec.evaluate(values);
  } catch (const CalculatorInputError& e) {
    throw InputError("calc " + spec.id() + ": --" + e.key() + e.reason());
  } catch (const std::invalid_argument& e) {
    throw InputError("calc " + spec.id() + ": " + e.what());
  }
  for (const auto& r : results) {
    const CalculatorOutput* out = spec.output(r.key);
    if (out->yesNo)
      c.note(out->label, r.key, r.valueSi != 0.0);
    else
      c.report(out->label, r.key, r.valueSi, out->quantity);
  }
}

}  // namespace

void registerCalc(CLI::App& app) {
  CLI::App* calc = app.add_subcommand("calc", "Field calculators (thesis Ch. IV and App. B)");
  calc->require_subcommand(1);
  for (const CalculatorSpec& spec : CalculatorSpec::all()) {
    auto ctx = std::make_shared<CalcContext>();
    ctx->spec = &spec;
    CLI::App* cmd = calc->add_subcommand(spec.id(), spec.heading());
    cmd->add_option("--units", ctx->unitsText, "unit system of inputs and output: si (default) or us")
        ->check(CLI::IsMember({"si", "us"}, CLI::ignore_case));
    cmd->add_option("--json", ctx->json, "write the results (SI, unit in the key) as JSON to this file");
    const bool fromRecord = spec.id() == kStressesId;
    if (fromRecord) cmd->add_option("RECORD", ctx->recordPath, "deltamatch-record CSV: gives every input but --depth");
    for (const auto& in : spec.inputs()) {
      CLI::Option* opt = nullptr;
      if (in.kind == CalculatorInput::Kind::Value) {
        ctx->values[in.key] = kNaN;
        opt = cmd->add_option("--" + in.key, ctx->values[in.key], optionHelp(in));
      } else {
        opt = cmd->add_option("--" + in.key, ctx->recordFiles[in.key], optionHelp(in));
      }
      // With a record front end, the record may give the required inputs; evaluate() checks them.
      if (in.required && !fromRecord) opt->required();
    }
    cmd->callback([ctx] {
      runCalculator(*ctx);
      ctx->finish();
    });
  }
}

}  // namespace dm::cli

#include "synth/ThesisTwins.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "record/RecordError.h"
#include "stats/CsvTable.h"
#include "synth/RecordGenerator.h"
#include "units/Units.h"

namespace dm {

namespace {

constexpr double kModulus_Pa = 30.0e6 * units::psi;
constexpr double kWaveSpeed_mps = 17000.0 * units::ft;
constexpr int kElements = 10;

int column(const CsvTable& t, const std::string& name) {
  const auto c = t.columnIndex(name);
  if (!c) throw RecordError(t.sourceName(), t.headerLine(), "missing column '" + name + "'");
  return *c;
}

double required(const CsvTable& t, int row, int col) {
  const auto v = t.number(row, col);
  if (!v) throw RecordError(t.sourceName(), t.lineOf(row), "empty cell in column '" + t.columns()[col] + "'");
  return *v;
}

//! Data-set key -> row index.
std::map<std::string, int> rowsBySet(const CsvTable& t, const std::string& key = "data_set") {
  std::map<std::string, int> rows;
  const int c = column(t, key);
  for (int r = 0; r < t.rowCount(); ++r) rows[t.cell(r, c)] = r;
  return rows;
}

std::string hammerPreset(const std::string& printed) {
  if (printed.rfind("D-12", 0) == 0) return "delmag-d12";
  if (printed.rfind("L.B", 0) == 0) return "link-belt-440";
  return {};
}

}  // namespace

std::vector<TwinSpec> ThesisTwins::readSpecs(const std::string& thesisDir, const std::string& shearCsv) {
  const CsvTable t21 = CsvTable::readFile(thesisDir + "/table_2_1.csv");
  const CsvTable t31 = CsvTable::readFile(thesisDir + "/table_3_1.csv");
  const CsvTable t33 = CsvTable::readFile(thesisDir + "/table_3_3.csv");
  const CsvTable t41 = CsvTable::readFile(thesisDir + "/table_4_1.csv");
  const CsvTable shear = CsvTable::readFile(shearCsv);

  // Table 3.1 prints the hammer once for a bracketed group of rows: later rows inherit it.
  std::map<std::string, std::string> hammerOf;
  {
    const int cSet = column(t31, "data_set");
    const int cHammer = column(t31, "hammer");
    std::string current;
    for (int r = 0; r < t31.rowCount(); ++r) {
      const std::string preset = hammerPreset(t31.cell(r, cHammer));
      if (!t31.cell(r, cHammer).empty()) {
        if (preset.empty())
          throw RecordError(t31.sourceName(), t31.lineOf(r), "unknown hammer '" + t31.cell(r, cHammer) + "'");
        current = preset;
      }
      hammerOf[t31.cell(r, cSet)] = current;
    }
  }
  const auto rows31 = rowsBySet(t31);
  const auto rows33 = rowsBySet(t33);
  const auto rows41 = rowsBySet(t41);
  const auto rows21 = rowsBySet(t21, "pile_no");

  std::vector<TwinSpec> specs;
  const int sSet = column(shear, "data_set");
  const int sBasis = column(shear, "basis");
  for (int r = 0; r < shear.rowCount(); ++r) {
    TwinSpec s;
    s.dataSet = shear.cell(r, sSet);
    const auto missing = [&](const CsvTable& t) {
      return RecordError(shear.sourceName(), shear.lineOf(r), "data set " + s.dataSet + " is not in " + t.sourceName());
    };
    const auto i31 = rows31.find(s.dataSet);
    const auto i33 = rows33.find(s.dataSet);
    const auto i41 = rows41.find(s.dataSet);
    if (i31 == rows31.end()) throw missing(t31);
    if (i33 == rows33.end()) throw missing(t33);
    if (i41 == rows41.end()) throw missing(t41);
    const auto i21 = rows21.find(s.dataSet);
    if (i21 == rows21.end()) throw missing(t21);
    s.skinQuake_m = required(t21, i21->second, column(t21, "q5_in")) * units::inch;
    s.toeQuake_m = required(t21, i21->second, column(t21, "q10_in")) * units::inch;
    s.pileName = t31.cell(i31->second, column(t31, "pile_name"));
    s.hammer = hammerOf[s.dataSet];
    if (s.hammer.empty()) throw RecordError(t31.sourceName(), t31.lineOf(i31->second), "no hammer for this set");
    s.length_m = required(t31, i31->second, column(t31, "length_ft")) * units::ft;
    const double impedance_kipspft = required(t41, i41->second, column(t41, "EA_over_c_kip_s_per_ft"));
    if (const auto area = t31.number(i31->second, column(t31, "area_in2")))
      s.area_m2 = *area * units::inch * units::inch;
    else  // Cincinnati: area not printed; from the Table 4.1 impedance, A = Z c / E
      s.area_m2 = impedance_kipspft * units::kip / units::ft * kWaveSpeed_mps / kModulus_Pa;
    s.shear_N = required(t33, i33->second, column(t33, "S_o_kip")) * units::kip;
    s.precompression_N = required(t33, i33->second, column(t33, "S_p_kip")) * units::kip;
    s.maxDamping_N = required(t33, i33->second, column(t33, "max_D_kip")) * units::kip;
    double sum = 0.0;
    for (int e = 0; e < kElements; ++e) {
      const std::string name = "e" + std::to_string(e + 1);
      const double w = required(shear, r, column(shear, name));
      if (w < 0.0) throw RecordError(shear.sourceName(), shear.lineOf(r), "negative weight in column '" + name + "'");
      s.shearWeights[static_cast<std::size_t>(e)] = w;
      sum += w;
      s.dampingZ[static_cast<std::size_t>(e)] = required(t41, i41->second, column(t41, name));
    }
    if (!(sum > 0.0)) throw RecordError(shear.sourceName(), shear.lineOf(r), "the shear weights sum to zero");
    for (double& w : s.shearWeights) w /= sum;
    s.shearBasis = shear.cell(r, sBasis);
    specs.push_back(std::move(s));
  }
  return specs;
}

SynthModel ThesisTwins::model(const TwinSpec& spec, double impactVelocity_mps, double dampingScale) {
  if (!(impactVelocity_mps > 0.0) || !(dampingScale >= 0.0))
    throw std::invalid_argument("twin model needs a positive impact velocity and a non-negative damping scale");
  SynthModel m;
  m.name = "Thesis twin of data set " + spec.dataSet + " (" + spec.pileName + ")";
  m.blow = "set " + spec.dataSet;
  m.seed = 3000 + static_cast<std::uint64_t>(std::stoi(spec.dataSet));
  m.units = units::System::US;
  m.pile =
      PileModel::uniform(spec.length_m, spec.area_m2, kModulus_Pa, kModulus_Pa / (kWaveSpeed_mps * kWaveSpeed_mps));
  m.elements = 300;
  m.hammer = HammerParams::preset(spec.hammer);
  m.hammer.impactVelocity_mps = impactVelocity_mps;
  m.precompression_N = spec.precompression_N;

  const double impedance = m.pile.impedanceAtTop();
  const double dx = spec.length_m / kElements;
  SynthSoil& soil = m.soil;
  soil.shape = ShaftShape::List;
  soil.skinQuake_m = spec.skinQuake_m;
  soil.toeQuake_m = spec.toeQuake_m;
  const double capacity = spec.capacity_N();
  for (int e = 0; e + 1 < kElements; ++e) {
    const auto k = static_cast<std::size_t>(e);
    const double from = e * dx;
    const double to = (e + 1) * dx;
    soil.shaftUltimate_N += spec.shearWeights[k] * capacity;
    soil.layers.push_back({from, to, spec.shearWeights[k]});
    soil.skinDamping_Nspm += dampingScale * spec.dampingZ[k] * impedance;
    soil.dampingLayers.push_back({from, to, spec.dampingZ[k]});
  }
  // The 10th element of the thesis's model carries the toe: its shear and damping act at the toe.
  soil.toeUltimate_N = spec.shearWeights[kElements - 1] * capacity;
  soil.toeDamping_Nspm = dampingScale * spec.dampingZ[kElements - 1] * impedance;
  if (soil.shaftUltimate_N <= 0.0) soil.layers = {{0.0, spec.length_m, 1.0}};
  if (soil.skinDamping_Nspm <= 0.0) soil.dampingLayers.clear();
  m.record.durationAfterImpact_Lc = 10.0;
  m.validate();
  return m;
}

TwinBuild ThesisTwins::build(const TwinSpec& spec) {
  const double minimumSet_m = 0.1 * units::inch;
  const double maximumVelocity_mps = 20.0 * units::ft;
  TwinBuild b;
  b.spec = spec;
  double velocity = 9.6 * units::ft;
  double scale = 1.0;
  for (int round = 0; round < 40; ++round) {
    b.model = model(spec, velocity, scale);
    b.result = RecordGenerator(b.model).generate();
    const double maxD = b.result.truth.maxDamping_N;
    const bool dampingOk =
        spec.maxDamping_N <= 0.0 || maxD <= 0.0 || std::abs(maxD - spec.maxDamping_N) <= 0.02 * spec.maxDamping_N;
    const bool setOk = b.result.truth.finalTopDisplacement_m >= minimumSet_m || velocity >= maximumVelocity_mps;
    if (dampingOk && setOk) break;
    if (!dampingOk) scale *= spec.maxDamping_N / maxD;  // max D is close to linear in the dampings
    if (!setOk) velocity = std::min(maximumVelocity_mps, 1.1 * velocity);
  }
  b.dampingScale = scale;
  return b;
}

}  // namespace dm

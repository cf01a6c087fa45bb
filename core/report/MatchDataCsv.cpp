#include "report/MatchDataCsv.h"

#include <stdexcept>

#include "common/AtomicFile.h"
#include "report/CsvWriter.h"
#include "units/DisplayUnit.h"

namespace dm {

namespace {
std::string withUnit(const char* name, units::Quantity q, units::System system) {
  return std::string(name) + " (" + units::DisplayUnit::of(q).label(system) + ")";
}
}  // namespace

std::vector<std::string> MatchDataCsv::header(units::System system) {
  using units::Quantity;
  return {withUnit("t", Quantity::Time, system),
          withUnit("F measured", Quantity::Force, system),
          withUnit("F computed", Quantity::Force, system),
          withUnit("Zv measured", Quantity::Force, system),
          withUnit("Zv computed", Quantity::Force, system),
          withUnit("WU measured", Quantity::Force, system),
          withUnit("WU computed", Quantity::Force, system)};
}

void MatchDataCsv::write(std::ostream& out, const SolutionSignals& s, units::System system) {
  const Eigen::Index n = s.t.size();
  if (s.measuredForce_N.size() != n || s.computedForce_N.size() != n || s.measuredZv_N.size() != n ||
      s.computedZv_N.size() != n)
    throw std::invalid_argument("match data CSV: the signals' histories differ in length from t");
  const Eigen::VectorXd wuMeasured = s.measuredWaveUp_N();
  const Eigen::VectorXd wuComputed = s.computedWaveUp_N();
  const double time = units::DisplayUnit::of(units::Quantity::Time).factor(system);
  const double force = units::DisplayUnit::of(units::Quantity::Force).factor(system);
  CsvWriter csv(out);
  csv.row(header(system));
  for (Eigen::Index k = 0; k < n; ++k)
    csv.row({CsvWriter::number(s.t(k) / time), CsvWriter::number(s.measuredForce_N(k) / force),
             CsvWriter::number(s.computedForce_N(k) / force), CsvWriter::number(s.measuredZv_N(k) / force),
             CsvWriter::number(s.computedZv_N(k) / force), CsvWriter::number(wuMeasured(k) / force),
             CsvWriter::number(wuComputed(k) / force)});
}

void MatchDataCsv::writeFile(const std::string& path, const SolutionSignals& signals, units::System system) {
  writeFileAtomically(path, [&](std::ostream& out) { write(out, signals, system); });
}

}  // namespace dm

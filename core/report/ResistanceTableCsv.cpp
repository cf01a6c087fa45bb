#include "report/ResistanceTableCsv.h"

#include <optional>
#include <stdexcept>

#include "common/AtomicFile.h"
#include "report/CsvWriter.h"
#include "units/DisplayUnit.h"

namespace dm {

namespace {
using units::DisplayUnit;
using units::Quantity;

std::string labelled(const char* name, const char* unit) { return std::string(name) + " (" + unit + ")"; }

//! Smith J = d / S0 in s/m or s/ft: the SI value of one display unit (1 s/ft = 1/0.3048 s/m).
double smithJFactor(units::System system) { return system == units::System::US ? 1.0 / units::ft : 1.0; }
}  // namespace

std::vector<std::string> ResistanceTableCsv::header(units::System system) {
  const char* force = DisplayUnit::of(Quantity::Force).label(system);
  return {"element",
          labelled("depth", DisplayUnit::of(Quantity::Length).label(system)),
          labelled("S0", force),
          labelled("quake", DisplayUnit::of(Quantity::SmallLength).label(system)),
          labelled("damping d", DisplayUnit::of(Quantity::Damping).label(system)),
          labelled("Smith J", system == units::System::US ? "s/ft" : "s/m"),
          labelled("max S", force),
          labelled("max D", force)};
}

void ResistanceTableCsv::write(std::ostream& out, const Solution& solution, const SolutionSignals& signals,
                               units::System system) {
  const SoilParameters& soil = solution.soil;
  const int n = soil.size();
  if (signals.elementDepth_m.size() != n || signals.maxStatic_N.size() != n || signals.maxDamping_N.size() != n)
    throw std::invalid_argument("resistance table CSV: the solution has " + std::to_string(n) +
                                " elements, its analysis " + std::to_string(signals.elementDepth_m.size()));
  const double length = DisplayUnit::of(Quantity::Length).factor(system);
  const double force = DisplayUnit::of(Quantity::Force).factor(system);
  const double quake = DisplayUnit::of(Quantity::SmallLength).factor(system);
  const double damping = DisplayUnit::of(Quantity::Damping).factor(system);
  const double j = smithJFactor(system);
  CsvWriter csv(out);
  csv.row(header(system));
  for (int e = 0; e < n; ++e) {
    const double s0 = soil.ultimate_N(e);
    const std::optional<double> smithJ =
        s0 > 0.0 ? std::optional<double>(soil.damping_Nspm(e) / s0 / j) : std::nullopt;  // undefined without S0
    csv.row({std::to_string(e + 1), CsvWriter::number(signals.elementDepth_m(e) / length),
             CsvWriter::number(s0 / force), CsvWriter::number(soil.quake_m(e) / quake),
             CsvWriter::number(soil.damping_Nspm(e) / damping), CsvWriter::number(smithJ),
             CsvWriter::number(signals.maxStatic_N(e) / force), CsvWriter::number(signals.maxDamping_N(e) / force)});
  }
}

void ResistanceTableCsv::writeFile(const std::string& path, const Solution& solution, const SolutionSignals& signals,
                                   units::System system) {
  writeFileAtomically(path, [&](std::ostream& out) { write(out, solution, signals, system); });
}

}  // namespace dm

#include "statics/ResultsTableCsv.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/AtomicFile.h"
#include "units/DisplayUnit.h"

namespace dm {

namespace {
using units::DisplayUnit;
using units::Quantity;

//! The SI value in the display unit, or an empty cell where it does not apply.
std::string cell(double si, Quantity q, units::System system) {
  if (!std::isfinite(si)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", si / DisplayUnit::of(q).factor(system));
  return buf;
}

std::string header(const char* name, Quantity q, units::System system) {
  const char* label = DisplayUnit::of(q).label(system);
  return std::string(name) + " [" + (*label ? label : "-") + "]";
}
}  // namespace

void writeResultsTableCsv(std::ostream& out, const ResultsTable& table, units::System system) {
  struct Column {
    const char* name;
    Quantity q;
  };
  const Column columns[] = {{"depth_top", Quantity::Length},
                            {"depth", Quantity::Length},
                            {"Ru", Quantity::Force},
                            {"force_in_pile", Quantity::Force},
                            {"sum_Ru", Quantity::Force},
                            {"unit_resistance", Quantity::ForcePerLength},
                            {"unit_resistance", Quantity::SkinFriction},
                            {"smith_damping", Quantity::SmithDamping},
                            {"quake", Quantity::SmallLength},
                            {"damping", Quantity::Damping}};
  out << "element [-]";
  for (const Column& c : columns) out << ',' << header(c.name, c.q, system);
  out << '\n';
  for (const ResultsTable::Row& r : table.rows()) {
    const double values[] = {r.depthTop_m,    r.depth_m,    r.ultimate_N,       r.pileForce_N, r.runningSum_N,
                             r.perLength_Npm, r.perArea_Pa, r.smithDamping_spm, r.quake_m,     r.damping_Nspm};
    out << (r.toe ? "toe " : "") << r.index;
    for (std::size_t k = 0; k < std::size(columns); ++k) out << ',' << cell(values[k], columns[k].q, system);
    out << '\n';
  }
  const ResultsTable::Totals& t = table.totals();
  struct Total {
    const char* name;
    double value;
    Quantity q;
  };
  const Total totals[] = {{"Ru total", t.ultimate_N, Quantity::Force},
                          {"Rs shaft", t.shaft_N, Quantity::Force},
                          {"Rb toe", t.toe_N, Quantity::Force},
                          {"Js shaft Smith damping", t.smithShaft_spm, Quantity::SmithDamping},
                          {"Jt toe Smith damping", t.smithToe_spm, Quantity::SmithDamping},
                          {"Jc shaft Case damping", t.caseShaft, Quantity::None},
                          {"Jc toe Case damping", t.caseToe, Quantity::None},
                          {"Jc total Case damping", t.caseTotal, Quantity::None},
                          {"Qs shaft quake", t.quakeShaft_m, Quantity::SmallLength},
                          {"Qt toe quake", t.quakeToe_m, Quantity::SmallLength},
                          {"max displacement", t.maxDisplacement_m, Quantity::SmallLength},
                          {"final displacement", t.finalDisplacement_m, Quantity::SmallLength}};
  out << "\nquantity,value,unit\n";
  for (const Total& x : totals) {
    const char* label = DisplayUnit::of(x.q).label(system);
    out << x.name << ',' << cell(x.value, x.q, system) << ',' << (*label ? label : "-") << '\n';
  }
}

void writeResultsTableCsvFile(const std::string& path, const ResultsTable& table, units::System system) {
  writeFileAtomically(path, [&](std::ostream& out) { writeResultsTableCsv(out, table, system); });
}

}  // namespace dm

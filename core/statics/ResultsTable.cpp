#include "statics/ResultsTable.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dm {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double ratio(double a, double b) { return b > 0.0 ? a / b : kNaN; }
}  // namespace

ResultsTable ResultsTable::build(const SoilParameters& soil, const Eigen::Ref<const Eigen::VectorXd>& topDepth_m,
                                 const Eigen::Ref<const Eigen::VectorXd>& bottomDepth_m, double impedance_Nspm,
                                 double maxDisplacement_m, double finalDisplacement_m,
                                 const ResultsTableParams& params) {
  params.validate();
  soil.validate();
  const int n = soil.size();
  if (n < 2) throw std::invalid_argument("results table: at least 2 soil elements (skin and toe) are needed");
  if (topDepth_m.size() != n || bottomDepth_m.size() != n)
    throw std::invalid_argument("results table: depths need one value per element (" + std::to_string(n) + ")");
  if (!topDepth_m.allFinite() || !bottomDepth_m.allFinite())
    throw std::invalid_argument("results table: depths must be finite");
  if (!std::isfinite(impedance_Nspm) || impedance_Nspm <= 0.0)
    throw std::invalid_argument("results table: the impedance Z must be finite and > 0");
  if (!std::isfinite(maxDisplacement_m) || !std::isfinite(finalDisplacement_m))
    throw std::invalid_argument("results table: displacements must be finite");

  ResultsTable table;
  table.m_params = params;
  const int toe = n - 1;
  const double total = soil.ultimate_N.sum();
  double sum = 0.0;
  for (int e = 0; e < n; ++e) {
    Row r;
    r.index = e + 1;
    r.toe = e == toe;
    r.depthTop_m = topDepth_m(e);
    r.depth_m = bottomDepth_m(e);
    r.ultimate_N = soil.ultimate_N(e);
    sum += r.ultimate_N;
    r.runningSum_N = sum;
    // Every spring at S_0 (A2, last stage): the pile below the element carries what lies below it.
    r.pileForce_N = r.toe ? r.ultimate_N : total - sum;
    if (r.toe) {
      r.perLength_Npm = kNaN;
      r.perArea_Pa = ratio(r.ultimate_N, params.toeArea_m2);
    } else {
      r.perLength_Npm = ratio(r.ultimate_N, r.depth_m - r.depthTop_m);
      r.perArea_Pa = params.perimeter_m > 0.0 ? r.perLength_Npm / params.perimeter_m : kNaN;
    }
    r.damping_Nspm = soil.damping_Nspm(e);
    r.smithDamping_spm = ratio(r.damping_Nspm, r.ultimate_N);  // J = d / R_u
    r.quake_m = soil.quake_m(e);
    table.m_rows.push_back(r);
  }

  Totals& t = table.m_totals;
  t.ultimate_N = total;
  t.toe_N = soil.ultimate_N(toe);
  t.shaft_N = soil.ultimate_N.head(toe).sum();
  const double shaftDamping = soil.damping_Nspm.head(toe).sum();
  const double toeDamping = soil.damping_Nspm(toe);
  t.smithShaft_spm = ratio(shaftDamping, t.shaft_N);
  t.smithToe_spm = ratio(toeDamping, t.toe_N);
  t.caseShaft = shaftDamping / impedance_Nspm;  // J_c = sum d / Z
  t.caseToe = toeDamping / impedance_Nspm;
  t.caseTotal = (shaftDamping + toeDamping) / impedance_Nspm;
  t.quakeShaft_m = ratio(soil.ultimate_N.head(toe).dot(soil.quake_m.head(toe)), t.shaft_N);
  t.quakeToe_m = soil.quake_m(toe);
  t.maxDisplacement_m = maxDisplacement_m;
  t.finalDisplacement_m = finalDisplacement_m;
  return table;
}

}  // namespace dm

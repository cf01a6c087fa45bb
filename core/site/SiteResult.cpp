#include "site/SiteResult.h"

#include <algorithm>
#include <stdexcept>

#include "statics/ResultsTable.h"

namespace dm {

SiteResult SiteResult::of(const Solution& solution, const PileModel& pile) {
  if (pile.empty()) throw std::invalid_argument("site result: the record has no pile");
  const auto n = static_cast<Eigen::Index>(solution.soil.size());
  // J and Q are ratios of the soil's own sums: they do not depend on where the elements sit, so equal
  // lengths along the pile serve (ResultsTable wants depths for its per-length values only).
  const double length_m = pile.length() / static_cast<double>(std::max<Eigen::Index>(n, 1));
  const Eigen::VectorXd top = Eigen::VectorXd::LinSpaced(n, 0.0, length_m * static_cast<double>(n - 1));
  const Eigen::VectorXd bottom = top.array() + length_m;
  const ResultsTable table = ResultsTable::build(solution.soil, top, bottom, pile.impedanceAtTop(), 0.0, 0.0);
  SiteResult r;
  r.capacity_N = solution.capacity();
  r.shaft_N = solution.shaftCapacity();
  r.toe_N = solution.toeCapacity();
  r.smithShaft_spm = table.totals().smithShaft_spm;
  r.smithToe_spm = table.totals().smithToe_spm;
  r.quakeShaft_m = table.totals().quakeShaft_m;
  r.quakeToe_m = table.totals().quakeToe_m;
  r.matchQuality = solution.quality.quality;
  return r;
}

}  // namespace dm

#include "match/LoadTestCorrelation.h"

#include <algorithm>
#include <stdexcept>

#include "record/BlowSignals.h"
#include "statics/Correlation.h"

namespace dm {

double maxDynamicTopDisplacement(const BlowSignals& blow) {
  if (blow.t.size() == 0 || blow.displacement.size() != blow.t.size())
    throw std::invalid_argument("maxDynamicTopDisplacement: the blow has no displacement signal");
  double atImpact = 0.0;
  double best = 0.0;
  bool started = false;
  for (Eigen::Index k = 0; k < blow.t.size(); ++k) {
    if (blow.t(k) < 0.0) continue;
    if (!started) {
      atImpact = blow.displacement(k);
      started = true;
    }
    best = std::max(best, blow.displacement(k) - atImpact);
  }
  return best;
}

CorrelationResult correlateWithLoadTest(const MatchReport& report, const BlowSignals& blow,
                                        const LoadTestCurve& loadTest) {
  const Solution& s = report.solution;
  if (!(s.shearTotal() > 0.0)) throw std::invalid_argument("correlateWithLoadTest: the solution has no shear");
  CorrelationParams p;
  p.length_m = blow.pile.length();
  p.axialStiffness_N = blow.pile.impedanceAtTop() * blow.pile.waveSpeedAtTop();  // EA = Z c
  p.predictedCapacity_N = s.capacity();
  for (Eigen::Index e = 0; e < s.soil.ultimate_N.size(); ++e)
    if (s.soil.ultimate_N(e) > 0.0) {
      p.quake_m = s.soil.quake_m(e);
      break;
    }
  return Correlation(loadTest).correlate(maxDynamicTopDisplacement(blow), p);
}

}  // namespace dm

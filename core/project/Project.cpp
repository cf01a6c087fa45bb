#include "project/Project.h"

namespace dm {

ConditioningParams ProjectBlow::conditioning() const {
  ConditioningParams p;
  p.impactTime_s = impactTime_s;
  p.precompression_N = precompression_N;
  p.timeShift_s = timeShift_s;
  p.useForceChannel = useForceChannel;
  p.useMotionChannel = useMotionChannel;
  p.zeroLine = zeroLine;
  p.finalSet_m = finalSet_m;
  p.strainZeroAfterBlow = strainZeroAfterBlow;
  p.forceCalibration = forceCalibration;
  p.motionCalibration = motionCalibration;
  return p;
}

const ProjectSolution* ProjectBlow::preferredSolution() const {
  for (const ProjectSolution& s : solutions)
    if (s.preferred) return &s;
  return nullptr;
}

}  // namespace dm

#include "quality/ChannelSignals.h"

#include <algorithm>

namespace dm {

ChannelSignals ChannelSignals::of(const Record& record, const BlowSignals& blow, ConditioningParams params) {
  params.impactTime_s = blow.impactTime_s;
  const std::size_t nf = record.force_N.size();
  const std::size_t nm = record.motion.size();
  ChannelSignals out;
  const char motionLetter = record.motionKind == MotionKind::Acceleration ? 'A' : 'V';
  // One condition() call per channel index conditions force k and motion k together.
  for (std::size_t k = 0; k < std::max(nf, nm); ++k) {
    ConditioningParams p = params;
    p.useForceChannel.assign(nf, false);
    p.useMotionChannel.assign(nm, false);
    p.useForceChannel[std::min(k, nf - 1)] = true;
    p.useMotionChannel[std::min(k, nm - 1)] = true;
    const BlowSignals s = condition(record, p);
    if (k < nf) {
      out.force_N.push_back(s.force);
      out.precompression_N.push_back(s.precompression_N);
      out.forceNames.push_back("F" + std::to_string(k + 1));
    }
    if (k < nm) {
      out.velocity_mps.push_back(s.velocity);
      out.motionNames.push_back(std::string(1, motionLetter) + std::to_string(k + 1));
    }
  }
  return out;
}

}  // namespace dm

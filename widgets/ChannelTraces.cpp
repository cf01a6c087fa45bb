#include "widgets/ChannelTraces.h"

#include <stdexcept>

namespace dm {

namespace {
std::vector<bool> only(std::size_t k, std::size_t n) {
  std::vector<bool> on(n, false);
  on[k] = true;
  return on;
}
}  // namespace

ChannelTraces ChannelTraces::compute(const Record& record, const ConditioningParams& params, const BlowSignals& blow) {
  if (record.sampleCount() != blow.size())
    throw std::invalid_argument("ChannelTraces::compute: the record and the blow differ in length");
  ConditioningParams p = params;
  p.impactTime_s = blow.impactTime_s;
  p.precompression_N = blow.precompression_N;
  ChannelTraces out;
  out.motionKind = record.motionKind;
  for (std::size_t k = 0; k < record.force_N.size(); ++k) {
    ConditioningParams q = p;
    q.useForceChannel = only(k, record.force_N.size());
    q.useMotionChannel.clear();  // the motion average is not used here and must not be empty
    out.force_N.push_back(condition(record, q).force);
  }
  for (std::size_t k = 0; k < record.motion.size(); ++k) {
    ConditioningParams q = p;
    q.useForceChannel.clear();
    q.useMotionChannel = only(k, record.motion.size());
    out.velocity_mps.push_back(condition(record, q).velocity);
  }
  return out;
}

}  // namespace dm

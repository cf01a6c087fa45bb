#pragma once
//! \file ChannelSignals.h
//! The individual channels of a record, each conditioned on its own with the impact of the averaged blow.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"

namespace dm {

//! Per-channel dynamic force and velocity, on the time axis of the conditioned blow (t = 0 at impact).
//! Each channel goes through dm::condition() alone (useForceChannel / useMotionChannel one-hot, the
//! impact fixed at the blow's), so S_p, baseline and integration are exactly those of conditioning.
struct ChannelSignals {
  std::vector<Eigen::VectorXd> force_N;       //!< F1.. minus each channel's own S_p
  std::vector<double> precompression_N;       //!< S_p estimated on each force channel
  std::vector<Eigen::VectorXd> velocity_mps;  //!< v1.. (integrated acceleration or measured velocity)
  std::vector<std::string> forceNames;        //!< "F1", "F2", ...
  std::vector<std::string> motionNames;       //!< "A1", ... (or "V1", ... for velocity records)

  //! Conditions every channel of \p record; \p params as used for \p blow (its impact time is taken).
  static ChannelSignals of(const Record& record, const BlowSignals& blow, ConditioningParams params = {});
};

}  // namespace dm

#pragma once
//! \file ChannelTraces.h
//! The individual force and velocity channels of a record, each conditioned like the averaged blow.

#include <vector>

#include <Eigen/Core>

#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"

namespace dm {

//! One entry per record channel, on the blow's time axis (t = 0 at the blow's impact).
struct ChannelTraces {
  std::vector<Eigen::VectorXd> force_N;       //!< F_k minus the blow's S_p, N
  std::vector<Eigen::VectorXd> velocity_mps;  //!< v_k integrated (or taken) as condition() does, m/s
  MotionKind motionKind = MotionKind::Acceleration;

  //! Conditions \p record once per channel with only that channel selected, the blow's impact time and
  //! S_p imposed (so every channel shares the blow's axis and S_p) and the other options of \p params.
  //! Throws std::invalid_argument when the record and the blow differ in length.
  static ChannelTraces compute(const Record& record, const ConditioningParams& params, const BlowSignals& blow);
};

}  // namespace dm

#pragma once
//! \file PileSplice.h
//! A splice with slack: a joint in the pile that carries compression only once its slack has closed, and
//! tension up to a limit (beyond it the joint slips and the slack grows).

namespace dm {

//! A splice at depth_m below the gauges (SI). Joint shortening w (the upper face's displacement minus the
//! lower face's): compression only once w > slack_m; no force while w_t <= w <= slack_m; tension for w < w_t,
//! at most tensionLimit_N, where w_t starts at 0 and follows w down when the tension would exceed the limit
//! (the joint slips open). The pile models give the joint its own law (LumpedMassSolver: the spring across
//! it; CharacteristicsSolver: two faces at one node, rigid in contact).
struct PileSplice {
  double depth_m = 0.0;
  double slack_m = 0.0;         //!< s >= 0
  double tensionLimit_N = 0.0;  //!< T >= 0 (0: no tension at all)
  //! Throws std::invalid_argument unless 0 < depth < \p pileLength_m and slack and limit are finite and >= 0.
  void validate(double pileLength_m) const;
};

}  // namespace dm

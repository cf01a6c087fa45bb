#pragma once
//! \file SpliceJoint.h
//! A PileSplice placed on a pile mesh.

namespace dm {

//! The splice of PileSplice on a mesh: \p index is the spring across it (LumpedPile) or the node it sits
//! at (CharacteristicsMesh, an interior node).
struct SpliceJoint {
  int index = 0;
  double slack_m = 0.0;
  double tensionLimit_N = 0.0;
};

}  // namespace dm

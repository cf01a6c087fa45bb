#pragma once
//! \file RecoverySet.h
//! The recovery study's blows (data/recovery): seeded random piles (steel pipe and H-pile, concrete, steel
//! over concrete), soils (toe share 10-80 %, uniform or triangular shaft, quakes within the matcher's 0.12 in bound,
//! damping as a fraction of EA/c),
//! drop hammers and cushions, precompression, SI and US records. Each blow is generated with either pile
//! model at a fine resolution, so that matching with the other model shows the model's own error rather
//! than hiding it (no inverse crime).

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/PileSolver.h"

namespace dm {

struct RecoverySetParams {
  std::uint64_t seed = 2026;
  int count = 24;
  PileModelKind pileModel = PileModelKind::Lumped;  //!< the generator's pile model
  int elements = 300;                               //!< generator soil elements (and lumped masses)
  void validate() const;                            //!< throws std::invalid_argument
};

//! The generator model JSON of each blow (SynthModel::fromJson reads them), in order; the same
//! seed gives the same models on every platform (portable uniform deviates from std::mt19937_64).
std::vector<nlohmann::json> recoverySetModels(const RecoverySetParams& params);

}  // namespace dm

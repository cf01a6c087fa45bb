#pragma once
//! \file Solution.h
//! A named set of soil parameters for one blow, with what it yields.

#include <algorithm>
#include <array>
#include <string>

#include "match/MatchQuality.h"
#include "soil/SoilModel.h"
#include "solver/PileSolver.h"

namespace dm {

//! One solution of a blow ("automatic", "thesis routine", "by inspection 1", ...). The soil holds the
//! dynamic shear S_{0,i} (S_p excluded); R_o = S_o + S_p (App. A3.7).
struct Solution {
  std::string name;
  std::string method;  //!< "auto", "thesis", "inspection"
  //! The pile model the solution was found and evaluated with (re-analyses use the same).
  PileModelKind pileModel = PileModelKind::Characteristics;
  //! Depth below the gauges where its soil starts (ForwardModelParams::soilTop_m, from an embedment), m;
  //! < 0: not given (A3.6). Re-analyses use the same (forwardParamsOf).
  double soilTop_m = -1.0;
  SoilParameters soil;
  double precompression_N = 0.0;
  MatchQuality quality;
  double maxDamping_N = 0.0;  //!< sum of the element maxima of D_i(t) in the final analysis (Ch. III.2)
  std::array<double, 2> capacityRange_N{0.0, 0.0};  //!< R_o range over near-equivalent matches
  std::array<double, 2> toeRange_N{0.0, 0.0};
  std::array<double, 2> shaftRange_N{0.0, 0.0};
  //! Share of S_p carried by each element before impact (static equilibrium under the precompression,
  //! see BlowMatcher); empty means "in proportion to S0" (A3.7).
  Eigen::VectorXd precompressionShare_N;
  int iterations = 0;
  double runtime_s = 0.0;

  //! A range was searched (the automatic match's near-equivalent matches): a [low, high] of positive width.
  //! The thesis routine, an edit by inspection or a match stopped early have none; a zero-width "range"
  //! would claim a certainty no search gave. One rule for the CLI, the Results dock and the report.
  [[nodiscard]] static bool knownRange(const std::array<double, 2>& r) { return r[1] > 0.0 && r[1] > r[0]; }
  [[nodiscard]] double shearTotal() const { return soil.totalUltimate(); }  //!< S_o
  [[nodiscard]] double toe() const { return soil.size() ? soil.ultimate_N(soil.size() - 1) : 0.0; }
  [[nodiscard]] double shaft() const { return shearTotal() - toe(); }
  //! S_p as the static load before impact: a negative pick (zero-line noise about a zero S_p, or a strain
  //! offset the conditioning took off the record) loads nothing, as in the static curve (BlowMatcher).
  [[nodiscard]] double staticPrecompression() const { return std::max(0.0, precompression_N); }
  [[nodiscard]] double capacity() const { return shearTotal() + staticPrecompression(); }  //!< R_o = S_o + S_p
  //! Static toe capacity: the dynamic toe plus its share of S_p.
  [[nodiscard]] double toeCapacity() const {
    if (precompressionShare_N.size() == soil.size() && soil.size() > 0)
      return toe() + precompressionShare_N(soil.size() - 1);
    return shearTotal() > 0.0 ? toe() * capacity() / shearTotal() : toe();
  }
  [[nodiscard]] double shaftCapacity() const { return capacity() - toeCapacity(); }
};

}  // namespace dm

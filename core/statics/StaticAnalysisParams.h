#pragma once
//! \file StaticAnalysisParams.h
//! Options of the static load-penetration analysis (App. A2).

namespace dm {

//! Options of StaticAnalysis. validate() throws std::invalid_argument.
struct StaticAnalysisParams {
  //! Put the soil of element 0 on the pile too. Off by default: the thesis assumes no reaction on the
  //! top element (A2.3, A3.6), so its S0 is ignored and does not count in R_u.
  bool topSoil = false;
  //! Hammer precompression S_p, N (App. A3.7 end): added to the S_{0,i} of the loaded elements in
  //! proportion to their own S_{0,i}, so R_u = sum S0 + S_p. Quakes are kept, so k_si grows likewise.
  double precompression_N = 0.0;
  //! Uplift (StaticAnalysis::uplift): the ratio of tension to compression skin resistance, S_t,i = ratio
  //! S_{0,i}, with the same quakes. 1 by default; tension skin is often taken lower.
  double tensionRatio = 1.0;

  //! precompression_N finite and >= 0; tensionRatio finite and > 0.
  void validate() const;
};

}  // namespace dm

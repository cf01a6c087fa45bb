#pragma once
//! \file PileCrackZone.h
//! Concrete cracked in tension (issue #18, section 5): a depth range of the pile whose cracks close under
//! compression (full modulus) and open under tension, which the reinforcement alone carries (a lower modulus).

namespace dm {

//! A zone from \p top_m to \p bottom_m below the gauges (SI) with the modulus E in compression and
//! tensionRatio * E in tension: bilinear and elastic, no hysteresis. A tension wave crosses the zone at
//! c_t = c sqrt(r) with impedance Z_t = Z sqrt(r) (c = sqrt(E/rho), Z = EA/c, A3.1); compression passes it
//! unchanged. Only the lumped-mass model carries it (LumpedMassSolver: the springs inside the zone);
//! CharacteristicsMesh refuses it (its cells have one travel time for both signs of the strain).
struct PileCrackZone {
  double top_m = 0.0;
  double bottom_m = 0.0;
  double tensionRatio = 1.0;  //!< r = E_tension / E, 0 < r <= 1
  //! Throws std::invalid_argument unless 0 <= top < bottom <= \p pileLength_m and 0 < r <= 1 (all finite).
  void validate(double pileLength_m) const;
};

}  // namespace dm

#pragma once
//! \file CrackedSpring.h
//! A spring of a LumpedPile that is softer in tension (PileCrackZone).

namespace dm {

//! Spring \p index has its stiffness k in compression (shortening w >= 0) and tensionRatio * k in tension.
//! The ratio is the spring's own: 1 / (integral of dx / (E_t A)) over its span, against k, so a spring only
//! partly inside a zone is softened in proportion (the zone's ends need not fall on the masses).
struct CrackedSpring {
  int index = 0;
  double tensionRatio = 1.0;  //!< 0 < ratio < 1
};

}  // namespace dm

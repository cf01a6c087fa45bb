#pragma once
//! \file PilePlug.h
//! The soil plug of an open-ended pipe pile: a mass moving rigidly with the toe, and a dashpot.

namespace dm {

//! Plug mass and damping at the toe (SI). The toe equation gains m_plug a + c_plug v: a bar ending in a
//! mass reflects a step as F_toe = 2 F_i exp(-(Z + c) t / m) (free toe: m = c = 0; a rigid end as m grows).
struct PilePlug {
  double mass_kg = 0.0;       //!< m_plug >= 0
  double damping_Nspm = 0.0;  //!< c_plug >= 0, acts in both directions (the plug moves with the toe)
  [[nodiscard]] bool empty() const { return mass_kg == 0.0 && damping_Nspm == 0.0; }
  //! Throws std::invalid_argument unless both are finite and >= 0.
  void validate() const;
};

}  // namespace dm

#pragma once
//! \file RecordGenerator.h
//! Seeded synthetic hammer-blow records with a known answer (the truth).
//!
//! Physics (also in data/README.md):
//! - Driving system (App. B, Fig. B.4c): ram (mass M_h, impact velocity v_h) -> hammer cushion
//!   (compression-only spring, loading stiffness k, unloading k/e^2 from the largest compression,
//!   Smith's coefficient of restitution e) -> helmet mass -> optional pile cushion (same law) -> pile
//!   top. Without a pile cushion the helmet is lumped with the pile top element. No gravity: during
//!   the few tens of ms of a blow its effect is negligible next to the impact forces.
//! - Pile: the pile below the gauges split into N >= 60 equal elements (default 100, finer than the
//!   10-40 elements of a match) plus one element of the top material above the gauges, lumped by
//!   PileModel::discretize (so non-uniform piles work). The gauges sit at the boundary between that
//!   top element and the first element below: gauge force = force in the first pile spring, gauge
//!   velocity and acceleration = mean of the two adjacent elements; the sampled acceleration is also
//!   averaged over one sampling interval (ideal anti-alias filter), force and velocity are point samples.
//! - Soil: every element below the gauges carries a skin dm::ElastoPlasticLaw, the last one also a
//!   toe law (C.1)-(C.6), used only through dm::ResistanceLaw trial()/commit(), so effects can
//!   decorate them.
//! - Integration: explicit central differences (leapfrog; velocities at half steps, the soil damper
//!   sees the previous half-step velocity), step dt <= 0.25 dL/c and small against every hammer,
//!   cushion, soil and damper time scale, and an integer fraction of the sampling interval, so samples
//!   fall on steps. Not the project's Newmark solver, so data and matcher are independent.
//! - Precompression S_p (App. B, Diesel hammers): a force on the helmet (on the pile top without a
//!   pile cushion) rising over a ramp that ends at impact, then constant through the blow. The ramp
//!   is S_p rampFraction(shape, s) with s = 0..1 (PrecompressionRamp.h; the default cycloidal one,
//!   S_p (s - sin(2 pi s) / (2 pi)), has a rate that starts and ends at zero), and lasts ramp_Lc L/c but
//!   at least minimumRampPeriods(shape) periods of the lowest mode of helmet, pile and elastic soil (a
//!   cycloidal ramp of n periods leaves at most 1 / (pi n (n^2 - 1)) of the static response as free
//!   vibration). The simulation starts at the ramp start, so at impact the soil springs carry S_p in
//!   static equilibrium and the pile is at rest. At impact the ram starts at v_h on an unstressed cushion.
//! - Gauges: 2 force and 2 acceleration channels = gain * true + offset (accel only) + Gaussian noise
//!   with sd = fraction * max |true|, drawn from std::mt19937_64(seed) in the order F1, F2, A1, A2,
//!   sample by sample, through a Box-Muller transform written here (std::normal_distribution differs
//!   between standard libraries).

#include <vector>

#include "synth/SynthModel.h"
#include "synth/SynthResult.h"

namespace dm {

//! Generates one blow from a SynthModel. Deterministic: the same model and seed give identical output.
class RecordGenerator {
 public:
  //! Name and version written to the truth and the record metadata.
  static constexpr const char* kGenerator = "deltamatch-synth 1";
  //! Validates the model (std::invalid_argument).
  explicit RecordGenerator(SynthModel model);
  [[nodiscard]] const SynthModel& model() const { return m_model; }
  //! Runs the simulation and adds the gauge imperfections.
  [[nodiscard]] SynthResult generate() const;
  //! \p blows blows on one pile (RSA): each starts from the rest state of the blow before (RestStateSolver on
  //! the generator's pile with every law's committed state; the residual forces are locked into the springs,
  //! the pile starts unstrained, the gauges read the change, as when they are zeroed before each blow).
  //! Blow b (1-based) has seed + b - 1 and blow name "b"; its truth holds the residual forces. Throws
  //! std::invalid_argument for blows < 1, a precompression (the head is not free at rest), or effects.
  [[nodiscard]] std::vector<SynthResult> generateSequence(int blows) const;

 private:
  //! One blow from the locked-in forces \p skinStart_N (per element; empty: none) and \p toeStart_N; fills the
  //! residual part of the truth (the rest state after the blow) when \p sequenceBlow > 0.
  [[nodiscard]] SynthResult generateBlow(const std::vector<double>& skinStart_N, double toeStart_N,
                                         int sequenceBlow) const;
  SynthModel m_model;
};

}  // namespace dm

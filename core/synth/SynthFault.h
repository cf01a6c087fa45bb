#pragma once
//! \file SynthFault.h
//! Measurement faults of a synthetic record (model JSON "faults": [...], issue #15): what a bad gauge,
//! amplifier or data entry does to the channels, applied after the gauge noise, so the blow, its truth
//! and the noise are those of the same model without the fault.

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "record/Record.h"
#include "synth/SynthResult.h"

namespace dm {

//! One measurement fault. Its magnitude is a number in the model JSON or a range [lo, hi] drawn
//! uniformly from std::mt19937_64 seeded with the model seed and the fault's index, so it is seeded too.
class SynthFault {
 public:
  virtual ~SynthFault() = default;
  //! The name used in the model JSON.
  [[nodiscard]] virtual std::string name() const = 0;
  //! The data-quality check (core/quality) that must flag this fault.
  [[nodiscard]] virtual std::string expectedCheck() const = 0;
  //! Changes the recorded channels (or the pile data written to the record) of \p record;
  //! \p truth holds the noiseless gauge signals, \p impactTime_s the impact on the record axis.
  virtual void apply(Record& record, const SynthHistory& truth, double impactTime_s) const = 0;
  //! The fault with its drawn magnitude and expected check, for the truth file.
  [[nodiscard]] virtual nlohmann::json toJson() const = 0;
};

//! Builds the fault described by \p spec, e.g. {"name": "clipping", "fraction": [0.5, 0.6]}; \p seed and
//! \p index seed the draw of ranged parameters. Catalogue (channels are 1 or 2, 0 = both):
//! - accel_zero_shift {channel, shift: fraction of the channel's peak |a|}: a step of the accelerometer
//!   zero at impact (check velocity_drift);
//! - loose_gauge {channel, amplitude: fraction of FMX, frequency_Hz, decay_ms}: a decaying ringing on
//!   one strain channel from impact (check loose_gauge);
//! - bending {amplitude}: +amplitude F on F1 and -amplitude F on F2 (check force_agreement);
//! - accel_calibration {channel, factor}: accelerometer gain error (check motion_agreement for one
//!   channel, proportionality for both);
//! - strain_calibration {channel, factor}: strain gain error (force_agreement for one, proportionality
//!   for both);
//! - clipping {fraction}: both accelerometers saturate at +-fraction of their peak |a| (check clipping);
//! - strain_offset {channel, offset: fraction of FMX}: a constant zero error of one strain channel
//!   (check pretrigger);
//! - wave_speed {factor}: the pile data written to the record has c x factor (E x factor^2, same
//!   density) (check wave_speed).
//! Throws std::invalid_argument naming the problem.
std::unique_ptr<SynthFault> makeSynthFault(const nlohmann::json& spec, std::uint64_t seed, std::size_t index);

}  // namespace dm

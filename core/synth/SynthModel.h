#pragma once
//! \file SynthModel.h
//! The input of the synthetic record generator: pile, hammer, soil, precompression, record and
//! gauges, seed and effects; read from and written to the model JSON (schema in data/README.md).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pile/PileModel.h"
#include "solver/PileSolver.h"
#include "synth/HammerParams.h"
#include "synth/PrecompressionRamp.h"
#include "synth/SynthEffect.h"
#include "synth/SynthFault.h"
#include "synth/SynthRecordParams.h"
#include "synth/SynthSoil.h"
#include "units/Units.h"

namespace dm {

//! Everything that defines one synthetic blow. SI throughout; \p units only picks the record file's units.
struct SynthModel {
  std::string name = "synthetic blow";
  std::string blow = "1";
  std::uint64_t seed = 1;                   //!< seeds std::mt19937_64 for the gauge noise
  units::System units = units::System::SI;  //!< units of the written record
  PileModel pile;                           //!< pile below the gauges, top segment first
  int elements = 100;                       //!< generator soil elements below the gauges, 60..1000
  //! The generator's pile: its own lumped chain (explicit, `elements` masses) or the characteristics model
  //! (cells of the generator's time step, soil elements at their centres). Matching studies generate with
  //! the other model from the one they match with (no inverse crime).
  PileModelKind pileModel = PileModelKind::Lumped;
  HammerParams hammer;
  double precompression_N = 0.0;  //!< S_p (App. B); 0 = none
  double precompressionRamp_Lc =
      10.0;  //!< ramp duration before impact, L/c units (lengthened if needed, RecordGenerator.h)
  RampShape precompressionRampShape = RampShape::Cycloidal;  //!< how S_p builds up over the ramp
  SynthSoil soil;
  SynthRecordParams record;
  std::vector<std::shared_ptr<const SynthEffect>> effects;  //!< applied in order
  //! Measurement faults (issue #15), applied in order to the noisy channels; empty = a sound record.
  std::vector<std::shared_ptr<const SynthFault>> faults;
  nlohmann::json source;  //!< the JSON the model was read from (echoed in the truth)

  //! Throws std::invalid_argument naming the bad part.
  void validate() const;
  //! Parses the model JSON. Unknown keys, missing required values, values in two units at once and
  //! unknown effects are errors: std::invalid_argument "pile.segments[0]: ...".
  static SynthModel fromJson(const nlohmann::json& j);
  //! Reads and parses a model file; error messages start with the file name.
  static SynthModel fromFile(const std::string& path);
  //! Canonical model JSON (SI keys); fromJson(toJson()) gives the same model.
  [[nodiscard]] nlohmann::json toJson() const;
};

}  // namespace dm

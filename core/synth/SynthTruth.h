#pragma once
//! \file SynthTruth.h
//! What the synthetic record was made from: the answer key written next to the record.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pile/PileModel.h"
#include "units/Units.h"

namespace dm {

//! One soil resistance of the generator (skin on an element, or the toe). SI.
struct SynthSoilEntry {
  double depth_m = 0.0;       //!< lower end of the element below the gauges (x_i); the toe is at L
  double ultimate_N = 0.0;    //!< S_{i,0}
  double quake_m = 0.0;       //!< q_i
  double damping_Nspm = 0.0;  //!< d_i
  bool toe = false;           //!< the toe resistance (C.5) rather than skin
};

//! The truth of one synthetic blow. Times are on the record's own axis. SI.
struct SynthTruth {
  std::string generator;  //!< generator name and version
  std::uint64_t seed = 0;
  nlohmann::json model;              //!< the model JSON as given
  double impactTime_s = 0.0;         //!< the instant the ram touches the hammer cushion
  double precompression_N = 0.0;     //!< S_p, constant on the pile top from impact on (App. B)
  PileModel pile;                    //!< below the gauges, after effects
  std::vector<SynthSoilEntry> soil;  //!< skin entries top to bottom, then the toe
  double shaftUltimate_N = 0.0;
  double toeUltimate_N = 0.0;
  double totalUltimate_N = 0.0;   //!< R_o: the capacity
  double skinDamping_Nspm = 0.0;  //!< sum of the skin d_i
  double toeDamping_Nspm = 0.0;
  double maxDamping_N = 0.0;                  //!< sum over the resistances of max_t |D_i(t)|
  double maxTopDisplacement_m = 0.0;          //!< max gauge displacement after impact, relative to impact
  double finalTopDisplacement_m = 0.0;        //!< gauge displacement at the record end, relative to impact
  double precompressionDisplacement_m = 0.0;  //!< gauge displacement at impact caused by S_p
  double maxTopVelocity_mps = 0.0;            //!< true max gauge velocity after impact
  double ramEnergy_J = 0.0;                   //!< 1/2 M_h v_h^2
  double timeStep_s = 0.0;                    //!< integration step of the generator
  double precompressionRamp_s = 0.0;          //!< duration of the S_p ramp before impact (0 = none)
  int elements = 0;                           //!< generator elements below the gauges
  nlohmann::json effects = nlohmann::json::array();
  //! Measurement faults with their drawn magnitudes and the check that must flag each (written only when present).
  nlohmann::json faults = nlohmann::json::array();
  units::System units = units::System::SI;  //!< units of the record file
  //! Blow sequences (RecordGenerator::generateSequence): the blow's number (1 = the first; 0 = a single blow,
  //! no residual keys written) and the residual forces (RSA), positive upwards on the pile: the skin holds the
  //! pile down (< 0) against the toe (> 0). At the start of the blow (the rest state of the blow before) and at
  //! rest after it, per generator element (skin) and at the toe.
  int sequenceBlow = 0;
  std::vector<double> residualSkinStart_N, residualSkinEnd_N;
  double residualToeStart_N = 0.0, residualToeEnd_N = 0.0;
  std::string restMessage;  //!< how the rest state after the blow was found (RestStateSolver)

  [[nodiscard]] double capacity_N() const { return totalUltimate_N; }
  //! R_o - S_p: the shear resistance a dynamic analysis of the record minus S_p sees (App. A3, B).
  [[nodiscard]] double dynamicShear_N() const { return totalUltimate_N - precompression_N; }
  //! The truth JSON (keys documented in data/README.md).
  [[nodiscard]] nlohmann::json toJson() const;
  //! Writes toJson() with 2-space indentation; throws std::runtime_error.
  void writeFile(const std::string& path) const;
};

}  // namespace dm

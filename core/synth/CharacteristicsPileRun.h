#pragma once
//! \file CharacteristicsPileRun.h
//! The record generator's pile by the method of characteristics (pile_model "characteristics"): the same
//! hammer, cushions, precompression and soil laws as the generator's lumped chain, on a pile without
//! numerical dispersion, so that a matching study can generate with the other model from the one it
//! matches with. The gauges are at the top node of the pile below them; the mass above the gauges (and
//! the helmet unless it is separate) is lumped there.

#include <functional>
#include <vector>

#include "pile/PileModel.h"
#include "soil/ResistanceLaw.h"
#include "synth/HammerParams.h"
#include "synth/SynthResult.h"

namespace dm {

struct CharacteristicsPileRun {
  const PileModel* pile = nullptr;
  const HammerParams* hammer = nullptr;
  double topMass_kg = 0.0;          //!< lumped at the gauge node (> 0)
  double dtMax = 0.0;               //!< the generator's step limit (hammer, cushion, soil time scales)
  double samplingInterval_s = 0.0;  //!< Ts
  long nPre = 0;                    //!< samples before impact
  long nSamples = 0;
  double impactTime_s = 0.0;                     //!< on the record axis
  double start_s = 0.0, end_s = 0.0;             //!< analysis span relative to impact (start <= 0)
  std::function<double(double)> precompression;  //!< S_p(t - impact)
  std::vector<ResistanceLaw*> skin;              //!< one per soil element, acting at its centre
  std::vector<double> skinDepth_m;               //!< the centre of each soil element below the gauges
  ResistanceLaw* toe = nullptr;                  //!< at the toe node
};

//! Runs the blow and fills \p hist at the record's samples (forces, velocity and displacement interpolated,
//! acceleration averaged over each sampling interval as the recorder's anti-alias filter), the largest
//! damping force of each soil element (toe last) and the work of S_p after impact. \p dt_s is the cell
//! travel time used. Throws std::invalid_argument on an inconsistent run.
void runCharacteristicsPile(const CharacteristicsPileRun& run, SynthHistory& hist, std::vector<double>& maxDamping_N,
                            double& precompressionWork_J, double& dt_s);

}  // namespace dm

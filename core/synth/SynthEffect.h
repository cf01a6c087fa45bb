#pragma once
//! \file SynthEffect.h
//! Extension point for named effects of the synthetic blow (model JSON "effects": [...]).

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "pile/PileModel.h"
#include "soil/ResistanceLaw.h"

namespace dm {

//! A named modification of the synthetic blow: it may change the pile below the gauges (a splice,
//! damage) and decorate or replace the soil law of any element (unloading quake, toe gap, damping
//! drop...) and delay the recorded force (signal lag). The generator applies effects in list order;
//! makeSynthEffect() builds the catalogue effects of core/diagnose (SynthModelEffect).
class SynthEffect {
 public:
  virtual ~SynthEffect() = default;
  //! The name used in the model JSON.
  [[nodiscard]] virtual std::string name() const = 0;
  //! The pile after this effect (the default keeps it).
  [[nodiscard]] virtual PileModel modifyPile(const PileModel& pile) const { return pile; }
  //! The law of soil element \p element (0 = first element below the gauges) after this effect.
  [[nodiscard]] virtual std::unique_ptr<ResistanceLaw> decorate(int element, bool toe,
                                                                std::unique_ptr<ResistanceLaw> law) const {
    (void)element;
    (void)toe;
    return law;
  }
  //! Delay of the recorded force channel behind the true force, s (signal lag); 0 by default.
  [[nodiscard]] virtual double forceLag_s() const { return 0.0; }
  //! The effect's entry for the truth file.
  [[nodiscard]] virtual nlohmann::json toJson() const = 0;
};

//! Builds the effect described by \p spec ({"name": ..., one number per parameter, e.g. {"name":
//! "damping_drop", "r": 0.3}}). Throws std::invalid_argument naming the problem (unknown name with the
//! list of known effects, a missing, extra or out-of-range parameter).
std::unique_ptr<SynthEffect> makeSynthEffect(const nlohmann::json& spec);

}  // namespace dm

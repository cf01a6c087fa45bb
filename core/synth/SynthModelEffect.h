#pragma once
//! \file SynthModelEffect.h
//! A catalogue effect (core/diagnose) hidden in a synthetic blow: the generator's pile, soil laws or force
//! channel carry it, the record does not say so.

#include "diagnose/ModelEffects.h"
#include "synth/SynthEffect.h"

namespace dm {

//! Wraps one ModelEffect for the generator. Effects that need the whole soil at once (residual_force)
//! or the model's pile mesh (radiation_damping) are not offered by the generator.
class SynthModelEffect final : public SynthEffect {
 public:
  //! Throws std::invalid_argument when the effect is not available in the generator.
  explicit SynthModelEffect(ModelEffect effect);
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] PileModel modifyPile(const PileModel& pile) const override;
  [[nodiscard]] std::unique_ptr<ResistanceLaw> decorate(int element, bool toe,
                                                        std::unique_ptr<ResistanceLaw> law) const override;
  [[nodiscard]] double forceLag_s() const override;
  [[nodiscard]] nlohmann::json toJson() const override;
  [[nodiscard]] const ModelEffect& effect() const { return m_effect; }

 private:
  ModelEffect m_effect;
};

}  // namespace dm

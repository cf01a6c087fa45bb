#include "synth/SynthModelEffect.h"

#include <stdexcept>

#include "soil/ElastoPlasticLaw.h"
#include "soil/ExtendedSoilLaw.h"

namespace dm {

SynthModelEffect::SynthModelEffect(ModelEffect effect) : m_effect(std::move(effect)) {
  const EffectInfo& info = effectInfo(m_effect.kind);
  if (m_effect.kind == EffectKind::ResidualForce || m_effect.kind == EffectKind::RadiationDamping)
    throw std::invalid_argument("effect '" + info.name + "' is not available in the generator");
  if (m_effect.values.size() != info.parameters.size())
    throw std::invalid_argument(info.name + " needs " + std::to_string(info.parameters.size()) + " parameter(s)");
  // Bounds that do not depend on the pile length; depths are checked against the pile in modifyPile.
  for (std::size_t k = 0; k < info.parameters.size(); ++k)
    if (!info.parameters[k].depthFraction) {
      ModelEffect probe = m_effect;
      for (std::size_t j = 0; j < probe.values.size(); ++j)
        if (info.parameters[j].depthFraction) probe.values[j] = 0.5;
      probe.validate(1.0);
      break;
    }
}

std::string SynthModelEffect::name() const { return toString(m_effect.kind); }

PileModel SynthModelEffect::modifyPile(const PileModel& pile) const {
  if (m_effect.kind != EffectKind::ImpedanceChange && m_effect.kind != EffectKind::Plug) return pile;
  m_effect.validate(pile.length());
  return ModelEffects({m_effect}).pile(pile);
}

std::unique_ptr<ResistanceLaw> SynthModelEffect::decorate(int /*element*/, bool toe,
                                                          std::unique_ptr<ResistanceLaw> law) const {
  if (!law || m_effect.kind == EffectKind::SignalLag || m_effect.kind == EffectKind::ImpedanceChange ||
      m_effect.kind == EffectKind::Plug)
    return law;
  ExtendedSoilParams p;
  if (const auto* plain = dynamic_cast<const ElastoPlasticLaw*>(law.get())) {
    const ElastoPlasticParams& e = plain->params();
    p.ultimate_N = e.ultimate_N;
    p.quake_m = e.quake_m;
    p.damping_Nspm = e.damping_Nspm;
    p.toe = e.toe;
  } else if (const auto* extended = dynamic_cast<const ExtendedSoilLaw*>(law.get())) {
    p = extended->params();
  } else {
    throw std::invalid_argument("effect '" + name() + "' cannot decorate the law " + law->describe());
  }
  if (p.toe != toe) throw std::invalid_argument("effect '" + name() + "': toe flag mismatch");
  applyEffect(m_effect, EffectLawContext{}, p);
  return std::make_unique<ExtendedSoilLaw>(p);
}

double SynthModelEffect::forceLag_s() const {
  return m_effect.kind == EffectKind::SignalLag ? m_effect.values.at(0) : 0.0;
}

nlohmann::json SynthModelEffect::toJson() const {
  const EffectInfo& info = effectInfo(m_effect.kind);
  nlohmann::json j;
  j["name"] = info.name;
  for (std::size_t k = 0; k < info.parameters.size(); ++k) j[info.parameters[k].name] = m_effect.values[k];
  return j;
}

}  // namespace dm

#include "synth/SynthEffect.h"

#include <stdexcept>

#include "synth/SynthModelEffect.h"

namespace dm {

std::unique_ptr<SynthEffect> makeSynthEffect(const nlohmann::json& spec) {
  std::string name;
  if (spec.is_string()) {
    name = spec.get<std::string>();
  } else if (spec.is_object() && spec.contains("name") && spec.at("name").is_string()) {
    name = spec.at("name").get<std::string>();
  } else {
    throw std::invalid_argument("an effect must be a name or an object with a string \"name\"");
  }
  ModelEffect effect{parseEffectKind(name), {}};
  const EffectInfo& info = effectInfo(effect.kind);
  if (!spec.is_object() && !info.parameters.empty())
    throw std::invalid_argument("effect '" + name + "' needs its parameter(s) in an object");
  for (const EffectParameter& p : info.parameters) {
    if (!spec.contains(p.name) || !spec.at(p.name).is_number())
      throw std::invalid_argument("effect '" + name + "': missing number \"" + p.name + "\" (" +
                                  (p.unit.empty() ? "dimensionless" : p.unit) + ")");
    effect.values.push_back(spec.at(p.name).get<double>());
  }
  if (spec.is_object())
    for (const auto& [key, value] : spec.items()) {
      (void)value;
      bool known = key == "name";
      for (const EffectParameter& p : info.parameters) known = known || key == p.name;
      if (!known) throw std::invalid_argument("effect '" + name + "': unknown key \"" + key + "\"");
    }
  return std::make_unique<SynthModelEffect>(std::move(effect));
}

}  // namespace dm

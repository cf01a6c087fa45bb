#include "calc/CalculatorSpec.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "calc/CalculatorInputError.h"

namespace dm {

CalculatorSpec::CalculatorSpec(std::string id, std::string title, std::string heading, std::string description,
                               std::vector<CalculatorInput> inputs, std::vector<CalculatorOutput> outputs,
                               Compute compute)
    : m_id(std::move(id)),
      m_title(std::move(title)),
      m_heading(std::move(heading)),
      m_description(std::move(description)),
      m_inputs(std::move(inputs)),
      m_outputs(std::move(outputs)),
      m_compute(std::move(compute)) {
  std::set<std::string> inputKeys, outputKeys;
  for (const auto& in : m_inputs)
    if (!inputKeys.insert(in.key).second)
      throw std::invalid_argument("calculator " + m_id + ": input " + in.key + " twice");
  for (const auto& out : m_outputs)
    if (!outputKeys.insert(out.key).second)
      throw std::invalid_argument("calculator " + m_id + ": output " + out.key + " twice");
}

const CalculatorSpec& CalculatorSpec::byId(const std::string& id) {
  for (const auto& spec : all())
    if (spec.id() == id) return spec;
  throw std::invalid_argument("no field calculator '" + id + "'");
}

const CalculatorInput* CalculatorSpec::input(const std::string& key) const {
  for (const auto& in : m_inputs)
    if (in.key == key) return &in;
  return nullptr;
}

const CalculatorOutput* CalculatorSpec::output(const std::string& key) const {
  for (const auto& out : m_outputs)
    if (out.key == key) return &out;
  return nullptr;
}

std::vector<CalculatorResult> CalculatorSpec::evaluate(const CalculatorValues& values) const {
  for (const auto& [key, v] : values.values()) {
    const CalculatorInput* in = input(key);
    if (in == nullptr || in->kind != CalculatorInput::Kind::Value)
      throw std::invalid_argument("calculator " + m_id + " has no number input " + key);
    if (!std::isfinite(v)) throw CalculatorInputError(key, in->label, " must be finite");
  }
  for (const auto& entry : values.records()) {
    const CalculatorInput* in = input(entry.first);
    if (in == nullptr || in->kind != CalculatorInput::Kind::Record)
      throw std::invalid_argument("calculator " + m_id + " has no record input " + entry.first);
  }
  for (const auto& in : m_inputs)
    if (in.required && !values.has(in.key)) throw CalculatorInputError(in.key, in.label, " is required");
  CalculatorEvaluation run(*this, values);
  m_compute(run);
  return run.results();
}

}  // namespace dm

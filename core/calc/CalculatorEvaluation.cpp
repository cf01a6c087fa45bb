#include "calc/CalculatorEvaluation.h"

#include <stdexcept>

#include "calc/CalculatorInputError.h"
#include "calc/CalculatorSpec.h"

namespace dm {

namespace {
const CalculatorInput& declaredInput(const CalculatorSpec& spec, const std::string& key) {
  const CalculatorInput* in = spec.input(key);
  if (in == nullptr) throw std::logic_error("calculator " + spec.id() + " has no input " + key);
  return *in;
}
}  // namespace

CalculatorEvaluation::CalculatorEvaluation(const CalculatorSpec& spec, const CalculatorValues& values)
    : m_spec(spec), m_values(values) {}

double CalculatorEvaluation::si(const std::string& key) const {
  const CalculatorInput& in = declaredInput(m_spec, key);
  if (const auto it = m_values.values().find(key); it != m_values.values().end()) return it->second;
  if (in.defaultSi) return *in.defaultSi;
  throw CalculatorInputError(key, in.label, " is required here");
}

void CalculatorEvaluation::record(const std::string& key, Eigen::VectorXd& t_s, Eigen::VectorXd& valuesSi) const {
  const CalculatorInput& in = declaredInput(m_spec, key);
  const auto it = m_values.records().find(key);
  if (it == m_values.records().end()) throw CalculatorInputError(key, in.label, " is required here");
  t_s = it->second.first;
  valuesSi = it->second.second;
}

void CalculatorEvaluation::report(const std::string& key, double valueSi) {
  if (m_spec.output(key) == nullptr) throw std::logic_error("calculator " + m_spec.id() + " has no output " + key);
  m_results.push_back({key, valueSi});
}

}  // namespace dm

#pragma once
//! \file CalculatorEvaluation.h
//! What a calculator's computation sees while CalculatorSpec::evaluate runs it.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calc/CalculatorResult.h"
#include "calc/CalculatorValues.h"

namespace dm {

class CalculatorSpec;

//! One run of a calculator: its inputs in SI (with the spec's defaults) and the results it reports.
//! Missing inputs throw CalculatorInputError naming the input's label.
class CalculatorEvaluation {
 public:
  //! Borrows \p spec and \p values for the duration of the run.
  CalculatorEvaluation(const CalculatorSpec& spec, const CalculatorValues& values);

  //! True if input \p key was given.
  [[nodiscard]] bool has(const std::string& key) const { return m_values.has(key); }
  //! SI value of number input \p key, or its default. Throws CalculatorInputError " is required here"
  //! when it was not given and has no default; std::logic_error for a key the spec does not declare.
  [[nodiscard]] double si(const std::string& key) const;
  //! Record input \p key in SI. Throws CalculatorInputError " is required here" when it was not given.
  void record(const std::string& key, Eigen::VectorXd& t_s, Eigen::VectorXd& valuesSi) const;

  //! Adds the result \p key (a declared output; std::logic_error otherwise).
  void report(const std::string& key, double valueSi);
  //! Adds the yes/no result \p key as 1 or 0.
  void note(const std::string& key, bool value) { report(key, value ? 1.0 : 0.0); }

  //! The results reported so far, in order.
  [[nodiscard]] const std::vector<CalculatorResult>& results() const { return m_results; }

 private:
  const CalculatorSpec& m_spec;
  const CalculatorValues& m_values;
  std::vector<CalculatorResult> m_results;
};

}  // namespace dm

#pragma once
//! \file CalculatorSpec.h
//! The field calculators of Ch. IV and App. B as declarative specs, rendered by `deltamatch-cli calc` and
//! the GUI's CalculatorsDialog alike.

#include <functional>
#include <string>
#include <vector>

#include "calc/CalculatorEvaluation.h"
#include "calc/CalculatorInput.h"
#include "calc/CalculatorOutput.h"
#include "calc/CalculatorResult.h"
#include "calc/CalculatorValues.h"

namespace dm {

//! One field calculator: id (the CLI sub-command), texts, inputs (units, defaults, bounds), outputs, and the
//! computation in SI on top of core/calc and core/statics. The inputs' defaults are defined here only.
class CalculatorSpec {
 public:
  //! The computation: reads inputs and reports outputs through \p run; throws std::invalid_argument for
  //! inputs it cannot use.
  using Compute = std::function<void(CalculatorEvaluation& run)>;

  //! \p id CLI sub-command, \p title dialog tab, \p heading CLI heading and sub-command help,
  //! \p description the dialog's introduction. Throws std::invalid_argument for repeated keys.
  CalculatorSpec(std::string id, std::string title, std::string heading, std::string description,
                 std::vector<CalculatorInput> inputs, std::vector<CalculatorOutput> outputs, Compute compute);

  //! The six calculators in dialog tab order: frequencies, impact-velocity, freefall-set, selection,
  //! damping, stresses.
  [[nodiscard]] static const std::vector<CalculatorSpec>& all();
  //! The calculator \p id; throws std::invalid_argument if there is none.
  [[nodiscard]] static const CalculatorSpec& byId(const std::string& id);

  [[nodiscard]] const std::string& id() const { return m_id; }                              //!< "frequencies"
  [[nodiscard]] const std::string& title() const { return m_title; }                        //!< "Frequencies"
  [[nodiscard]] const std::string& heading() const { return m_heading; }                    //!< CLI heading
  [[nodiscard]] const std::string& description() const { return m_description; }            //!< dialog introduction
  [[nodiscard]] const std::vector<CalculatorInput>& inputs() const { return m_inputs; }     //!< in form order
  [[nodiscard]] const std::vector<CalculatorOutput>& outputs() const { return m_outputs; }  //!< all possible
  //! The input \p key, or nullptr.
  [[nodiscard]] const CalculatorInput* input(const std::string& key) const;
  //! The output \p key, or nullptr.
  [[nodiscard]] const CalculatorOutput* output(const std::string& key) const;

  //! Runs the calculator on \p values (SI; inputs not given take their defaults) and returns the outputs
  //! that apply, in order. Throws CalculatorInputError for a required input not given (" is required") or
  //! a non-finite one (" must be finite"), std::invalid_argument for an unknown key or for inputs the
  //! calculation cannot use (the engine's message).
  [[nodiscard]] std::vector<CalculatorResult> evaluate(const CalculatorValues& values) const;

 private:
  std::string m_id;
  std::string m_title;
  std::string m_heading;
  std::string m_description;
  std::vector<CalculatorInput> m_inputs;
  std::vector<CalculatorOutput> m_outputs;
  Compute m_compute;
};

}  // namespace dm

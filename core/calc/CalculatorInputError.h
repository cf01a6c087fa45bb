#pragma once
//! \file CalculatorInputError.h
//! The error CalculatorSpec::evaluate throws for a missing or unusable input.

#include <stdexcept>
#include <string>
#include <utility>

namespace dm {

//! std::invalid_argument "<label><reason>" ("Pile area A is required here") that also names the input's
//! key and the reason alone, so that the CLI can name its option instead ("--area is required here").
class CalculatorInputError : public std::invalid_argument {
 public:
  CalculatorInputError(std::string key, const std::string& label, std::string reason)
      : std::invalid_argument(label + reason), m_key(std::move(key)), m_reason(std::move(reason)) {}

  //! The CalculatorInput key ("area").
  [[nodiscard]] const std::string& key() const { return m_key; }
  //! The message without the label (" is required here").
  [[nodiscard]] const std::string& reason() const { return m_reason; }

 private:
  std::string m_key;
  std::string m_reason;
};

}  // namespace dm

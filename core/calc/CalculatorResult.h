#pragma once
//! \file CalculatorResult.h
//! One value computed by CalculatorSpec::evaluate.

#include <string>

namespace dm {

//! One computed output: the CalculatorOutput key and the SI value (1/0 for yes/no outputs).
struct CalculatorResult {
  std::string key;       //!< CalculatorOutput::key
  double valueSi = 0.0;  //!< SI value
};

}  // namespace dm

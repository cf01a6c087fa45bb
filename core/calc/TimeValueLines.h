#pragma once
//! \file TimeValueLines.h
//! The text form of a calculator's record input: one sample "t (ms), value" a line.

#include <string>

#include <Eigen/Core>

namespace dm {

//! Parses the lines "t, value" of \p text (separated by commas, semicolons, tabs or spaces): t in ms, the
//! value in a display unit worth \p valueFactor SI. Lines that do not start with a number (headers,
//! comments) and blank lines are skipped. Throws std::invalid_argument starting with \p what:
//! "<what>, line N: expected two numbers 't (ms), value'", "<what>, line N: values must be finite" or
//! "<what> needs at least 2 samples".
void parseTimeValueLines(const std::string& text, double valueFactor, const std::string& what, Eigen::VectorXd& t_s,
                         Eigen::VectorXd& valuesSi);

}  // namespace dm

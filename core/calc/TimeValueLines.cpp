#include "calc/TimeValueLines.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "units/Units.h"

namespace dm {

namespace {

//! The tokens of one line, split at commas, semicolons and white space.
std::vector<std::string> sampleTokens(std::string line) {
  for (char& ch : line)
    if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string token; in >> token;) tokens.push_back(token);
  return tokens;
}

//! \p token as a number if all of it is one.
bool sampleNumber(const std::string& token, double& value) {
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

}  // namespace

void parseTimeValueLines(const std::string& text, double valueFactor, const std::string& what, Eigen::VectorXd& t_s,
                         Eigen::VectorXd& valuesSi) {
  std::vector<double> ts, vs;
  std::istringstream lines(text);
  std::string line;
  for (int lineNo = 1; std::getline(lines, line); ++lineNo) {
    const std::vector<std::string> tokens = sampleTokens(line);
    double a = 0.0, b = 0.0;
    if (tokens.empty() || !sampleNumber(tokens[0], a)) continue;
    if (tokens.size() != 2 || !sampleNumber(tokens[1], b))
      throw std::invalid_argument(what + ", line " + std::to_string(lineNo) + ": expected two numbers 't (ms), value'");
    if (!std::isfinite(a) || !std::isfinite(b))
      throw std::invalid_argument(what + ", line " + std::to_string(lineNo) + ": values must be finite");
    ts.push_back(a * units::ms);
    vs.push_back(b * valueFactor);
  }
  if (ts.size() < 2) throw std::invalid_argument(what + " needs at least 2 samples");
  const auto n = static_cast<Eigen::Index>(ts.size());
  t_s = Eigen::Map<const Eigen::VectorXd>(ts.data(), n);
  valuesSi = Eigen::Map<const Eigen::VectorXd>(vs.data(), n);
}

}  // namespace dm

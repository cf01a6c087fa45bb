#pragma once
//! \file CalculatorValues.h
//! The SI input values given to a field calculator (CalculatorSpec::evaluate).

#include <map>
#include <string>
#include <utility>

#include <Eigen/Core>

namespace dm {

//! The inputs a user gave, by CalculatorInput key, in SI: numbers and records. Inputs not set are absent
//! (the calculator then uses its default, or needs no value).
class CalculatorValues {
 public:
  //! Sets number input \p key to \p valueSi.
  void set(const std::string& key, double valueSi) { m_values[key] = valueSi; }
  //! Sets record input \p key: times \p t_s [s] and values \p valuesSi [SI].
  void setRecord(const std::string& key, Eigen::VectorXd t_s, Eigen::VectorXd valuesSi) {
    m_records[key] = {std::move(t_s), std::move(valuesSi)};
  }
  //! True if \p key was set (number or record).
  [[nodiscard]] bool has(const std::string& key) const { return m_values.count(key) > 0 || m_records.count(key) > 0; }
  //! The numbers set, by key.
  [[nodiscard]] const std::map<std::string, double>& values() const { return m_values; }
  //! The records set, by key: {t [s], values [SI]}.
  [[nodiscard]] const std::map<std::string, std::pair<Eigen::VectorXd, Eigen::VectorXd>>& records() const {
    return m_records;
  }

 private:
  std::map<std::string, double> m_values;
  std::map<std::string, std::pair<Eigen::VectorXd, Eigen::VectorXd>> m_records;
};

}  // namespace dm

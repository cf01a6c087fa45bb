#pragma once
//! \file QualityReport.h
//! The data-quality screening of one conditioned blow: its checks and the overall status.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quality/QualityCheck.h"

namespace dm {

//! Checks of one blow, in a fixed order; overall() is the worst status.
class QualityReport {
 public:
  void add(QualityCheck check);
  [[nodiscard]] const std::vector<QualityCheck>& checks() const { return m_checks; }
  //! The check named \p name, or nullptr.
  [[nodiscard]] const QualityCheck* find(const std::string& name) const;
  //! Worst status of all checks (pass when there are none).
  [[nodiscard]] QualityStatus overall() const;
  //! Earliest start and latest end of the time ranges at fault of the non-passing checks, if any.
  [[nodiscard]] std::optional<double> faultStart_s() const;
  [[nodiscard]] std::optional<double> faultEnd_s() const;
  //! "clipping A1, A2; proportionality": the non-passing checks of status \p atLeast or worse.
  [[nodiscard]] std::string summary(QualityStatus atLeast = QualityStatus::Warn) const;
  //! {"status", "checks": [{name, status, value, limit, rule, band?, unit, message, channels?, fault_start_s?,
  //! ...}]} (rule "at_most", "at_least" or "within"; band [low, high] with "within");
  //! with \p onlyFlagged only the warned and failed checks are listed.
  [[nodiscard]] nlohmann::json toJson(bool onlyFlagged = false) const;

 private:
  std::vector<QualityCheck> m_checks;
};

//! The JSON object of one check (NaN values as null): name, status, value, limit, rule, band (rule "within"),
//! unit, message and where they apply channels, fault_start_s, fault_end_s.
nlohmann::json toJson(const QualityCheck& check);

}  // namespace dm

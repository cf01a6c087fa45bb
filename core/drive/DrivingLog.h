#pragma once
//! \file DrivingLog.h
//! The driving log of a pile: contiguous depth increments with their blow counts, and the depth of blow k
//! of the drive.
//!
//! The rule for blow depths: the blows of increment i are spread evenly over it, so blow k of the drive
//! (1-based, counted from the log's first increment) is at the depth where the cumulative blow count
//! reaches k, interpolated linearly inside the increment where that happens:
//!   N_i = sum over j <= i of blows_j,  i = the first increment with N_i >= k,
//!   depth(k) = from_i + (k - N_{i-1}) / blows_i (depth_i - from_i).
//! A blow beyond the last blow of the log has no depth (the log does not say where it was struck).

#include <optional>
#include <vector>

#include "drive/DrivingLogRow.h"

namespace dm {

class DrivingLog {
 public:
  //! An empty log.
  DrivingLog() = default;
  //! Throws std::invalid_argument naming the row (1-based) when the rows are not contiguous (each starts
  //! where the one before ends), a depth is not finite or does not increase, a blow count is not finite
  //! and >= 0, or a stroke is not finite and > 0.
  explicit DrivingLog(std::vector<DrivingLogRow> rows);

  [[nodiscard]] const std::vector<DrivingLogRow>& rows() const { return m_rows; }
  [[nodiscard]] bool empty() const { return m_rows.empty(); }
  //! All blows of the log (the sum of the increments' blows).
  [[nodiscard]] double totalBlows() const;
  //! The depth where the log ends (the toe at the end of drive); 0 for an empty log.
  [[nodiscard]] double finalDepth_m() const { return m_rows.empty() ? 0.0 : m_rows.back().depth_m; }
  //! Index of the increment in which blow \p blow (1-based) was struck; empty beyond the log or for blow < 1.
  [[nodiscard]] std::optional<std::size_t> incrementOfBlow(int blow) const;
  //! The depth of blow \p blow by the rule in the file comment; empty beyond the log or for blow < 1.
  [[nodiscard]] std::optional<double> depthOfBlow_m(int blow) const;

 private:
  std::vector<DrivingLogRow> m_rows;
};

}  // namespace dm

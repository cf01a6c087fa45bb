#pragma once
//! \file SetupAnalysis.h
//! Set-up of a pile: the capacity of each test event against the time since the end of drive, and the
//! setup factor R_restrike / R_EOD.
//!
//! Each event counts with its representative blow (SiteEventResult.h: the last matched blow of the end of
//! drive, the first of a restrike). The reference is the first end-of-drive event with a result (by date);
//! times are days after it (events before it have negative times). The setup factor is the capacity of the
//! latest restrike or beginning-of-restrike event with a result over that of the reference; the shaft setup
//! factor is the same ratio of the shaft resistances (set-up is mostly on the shaft).

#include <optional>
#include <vector>

#include "site/SetupPoint.h"
#include "site/SiteEventResult.h"

namespace dm {

class SetupAnalysis {
 public:
  //! From the events of one pile (SiteDatabase::eventResults); events without a result are left out.
  explicit SetupAnalysis(const std::vector<SiteEventResult>& events);

  //! The events with a result, by date.
  [[nodiscard]] const std::vector<SetupPoint>& points() const { return m_points; }
  //! Index in points() of the end-of-drive reference; empty without one (then days count from the first event).
  [[nodiscard]] std::optional<std::size_t> reference() const { return m_reference; }
  //! Index in points() of the latest restrike (or beginning of restrike); empty without one.
  [[nodiscard]] std::optional<std::size_t> latestRestrike() const { return m_restrike; }
  //! R_restrike / R_EOD; empty without both.
  [[nodiscard]] std::optional<double> setupFactor() const;
  //! Shaft_restrike / Shaft_EOD; empty without both or with no shaft at the end of drive.
  [[nodiscard]] std::optional<double> shaftSetupFactor() const;

 private:
  std::vector<SetupPoint> m_points;
  std::optional<std::size_t> m_reference;
  std::optional<std::size_t> m_restrike;
};

}  // namespace dm

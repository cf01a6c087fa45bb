#pragma once
//! \file SitePileVerdict.h
//! A pile against its required capacity: the capacity of its latest test event with a result.

#include <optional>
#include <string>

#include "site/SiteEventResult.h"

namespace dm {

struct SitePileVerdict {
  std::string pileName;
  std::optional<double> requiredCapacity_N;
  std::optional<SiteEventResult> governing;  //!< the latest event (by date) with a result
  //! The governing event's capacity, when there is one.
  [[nodiscard]] std::optional<double> capacity_N() const;
  //! capacity / required; empty without both.
  [[nodiscard]] std::optional<double> ratio() const;
  //! ratio() >= 1; empty without a ratio.
  [[nodiscard]] std::optional<bool> passes() const;
};

}  // namespace dm

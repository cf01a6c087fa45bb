#pragma once
//! \file Progress.h
//! Progress, snapshot and cancellation callbacks for long engine computations.
//! The engine never includes Qt; the widgets layer adapts these callbacks to signals.

#include <algorithm>
#include <any>
#include <functional>
#include <string>

namespace dm {

//! Optional callbacks handed to long computations. Every member may be empty.
struct Progress {
  //! Fraction done in [0, 1] and a short message.
  std::function<void(double, const std::string&)> report;
  //! A partial result (the concrete type is documented by the computation).
  std::function<void(const std::any&)> snapshot;
  //! Polled often; returning true asks the computation to stop at the next safe point.
  std::function<bool()> isCancelled;

  void notify(double fraction, const std::string& message) const {
    if (report) report(fraction, message);
  }
  void post(const std::any& partial) const {
    if (snapshot) snapshot(partial);
  }
  [[nodiscard]] bool cancelled() const { return isCancelled && isCancelled(); }
  //! The same callbacks for a stage that covers [from, to] of the whole: the stage's fractions 0..1 are
  //! reported as from..to, so a computation made of stages reports a fraction that never goes back.
  [[nodiscard]] Progress within(double from, double to) const {
    Progress p = *this;
    if (report) {
      p.report = [parent = report, from, to](double f, const std::string& message) {
        parent(from + (to - from) * std::clamp(f, 0.0, 1.0), message);
      };
    }
    return p;
  }
};

}  // namespace dm

#pragma once
//! \file Progress.h
//! Progress, snapshot and cancellation callbacks for long engine computations.
//! The engine never includes Qt; the widgets layer adapts these callbacks to signals.

#include <algorithm>
#include <functional>
#include <string>

namespace dm {

struct ThesisSnapshot;     // match/ThesisRoutine.h
struct OptimizerSnapshot;  // match/Optimizer.h

//! Optional callbacks handed to long computations. Every member may be empty.
//! The partial results are typed, one callback per kind, so that a receiver needs no cast and the compiler
//! checks what each computation posts.
struct Progress {
  //! Fraction done in [0, 1] and a short message.
  std::function<void(double, const std::string&)> report;
  //! The thesis routine's state after every lumped-mass analysis.
  std::function<void(const ThesisSnapshot&)> thesisSnapshot;
  //! The optimizer's state after every accepted Levenberg-Marquardt step.
  std::function<void(const OptimizerSnapshot&)> optimizerSnapshot;
  //! Polled often; returning true asks the computation to stop at the next safe point.
  std::function<bool()> isCancelled;

  void notify(double fraction, const std::string& message) const {
    if (report) report(fraction, message);
  }
  void post(const ThesisSnapshot& partial) const {
    if (thesisSnapshot) thesisSnapshot(partial);
  }
  void post(const OptimizerSnapshot& partial) const {
    if (optimizerSnapshot) optimizerSnapshot(partial);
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

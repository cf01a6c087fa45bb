#pragma once
//! \file MatchStatus.h
//! How a match stopped (MatchReport::status): one value per stopping criterion of the thesis routine and of
//! the optimizer (whose convergence criteria are those of BoundedLeastSquares.h's LeastSquaresTermination).

#include <string>

namespace dm {

//! The criterion that ended a match.
enum class MatchStatus {
  ThesisFinished,     //!< method thesis: the routine ran its damping distributions and cycles to the end
  FunctionTolerance,  //!< auto, converged: an accepted step lowered the cost by less than the function tolerance
  NoDescentStep,      //!< auto, converged as far as it can: no damped step lowered the cost
  AllAtBounds,        //!< auto, converged: every unknown is held at a bound by the gradient
  IterationLimit,     //!< auto, not converged: the iteration limit was reached
  TimeLimit,          //!< auto, not converged: the time limit was reached (no capacity range is given)
  Cancelled           //!< cancelled by the user; the last complete state is kept
};

//! Every value, in declaration order (for tables and tests). Header only: no source of its own, so that the
//! unity batches of dm_core stay as they are.
inline constexpr MatchStatus kMatchStatuses[] = {
    MatchStatus::ThesisFinished, MatchStatus::FunctionTolerance, MatchStatus::NoDescentStep, MatchStatus::AllAtBounds,
    MatchStatus::IterationLimit, MatchStatus::TimeLimit,         MatchStatus::Cancelled};

//! A stable identifier: "thesis_finished", "function_tolerance", ... (the `termination` key of the match JSON).
inline const char* toString(MatchStatus s) {
  switch (s) {
    case MatchStatus::ThesisFinished:
      return "thesis_finished";
    case MatchStatus::FunctionTolerance:
      return "function_tolerance";
    case MatchStatus::NoDescentStep:
      return "no_descent_step";
    case MatchStatus::AllAtBounds:
      return "all_at_bounds";
    case MatchStatus::IterationLimit:
      return "iteration_limit";
    case MatchStatus::TimeLimit:
      return "time_limit";
    case MatchStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

//! The words that name the criterion. The engine's message for a match that stopped so contains them
//! (BoundedLeastSquares.cpp, Optimizer.cpp and BlowMatcher.cpp use these phrases), e.g. "function tolerance".
inline const char* criterion(MatchStatus s) {
  switch (s) {
    case MatchStatus::ThesisFinished:
      return "thesis routine finished";
    case MatchStatus::FunctionTolerance:
      return "function tolerance";
    case MatchStatus::NoDescentStep:
      return "no damped step lowered the cost";
    case MatchStatus::AllAtBounds:
      return "held at their bounds";
    case MatchStatus::IterationLimit:
      return "iteration limit";
    case MatchStatus::TimeLimit:
      return "time limit";
    case MatchStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

//! One sentence saying what the criterion means, for a reader of the report (contains criterion()).
inline std::string describe(MatchStatus s) {
  const std::string c = criterion(s);
  switch (s) {
    case MatchStatus::ThesisFinished:
      return c + ": every damping distribution and cycle of the routine was analysed";
    case MatchStatus::FunctionTolerance:
      return "converged: an accepted step lowered the cost by less than the " + c;
    case MatchStatus::NoDescentStep:
      return "converged as far as it can: " + c;
    case MatchStatus::AllAtBounds:
      return "converged: every unknown is " + c + " by the gradient";
    case MatchStatus::IterationLimit:
      return c + " reached before convergence";
    case MatchStatus::TimeLimit:
      return c + " reached before convergence: no capacity, toe or shaft range is given";
    case MatchStatus::Cancelled:
      return c + " by the user; the last complete state is kept";
  }
  return c;
}

}  // namespace dm

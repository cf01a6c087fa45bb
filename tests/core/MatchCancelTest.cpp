// Cancellation of the thesis routine and of the optimizer: a request made while they run stops them
// after at most 2 more lumped-mass analyses (the check sits between analyses; one may be under way on each
// of two threads) and leaves the last complete state: the parameters of the last snapshot, finite and
// non-negative. The work is asserted, not the wall time (about 1-30 ms here, printed), which a loaded
// machine or a sanitizer stretches: the 100 ms bound this test had failed under ASan at load 6.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <string>
#include <type_traits>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/ForwardModel.h"
#include "match/MatchReportJson.h"
#include "match/Optimizer.h"
#include "match/ThesisRoutine.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

using Clock = std::chrono::steady_clock;

dm::BlowSignals blow() {
  return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv")));
}

bool valid(const dm::SoilParameters& s) {
  return s.size() > 0 && s.ultimate_N.allFinite() && s.damping_Nspm.allFinite() && (s.ultimate_N.array() >= 0).all() &&
         (s.damping_Nspm.array() >= 0).all();
}

// What a cancel request cost: the time from the request to the return of run() (printed only: a loaded
// machine or a sanitizer stretches it) and the solver runs started after the request (asserted).
struct CancelCost {
  double latency_s = 0.0;
  long solverRunsAfter = 0;
};

// Cancels at the k-th snapshot of type Snapshot.
template <typename Snapshot, typename Run>
CancelCost cancelAfterSnapshots(int k, Run run, Snapshot& lastSnapshot) {
  std::atomic<bool> cancel{false};
  std::atomic<int> seen{0};
  Clock::time_point requested;
  long runsAtRequest = 0;
  std::mutex m;
  dm::Progress p;
  p.isCancelled = [&] { return cancel.load(); };
  const auto onSnapshot = [&](const Snapshot& s) {
    std::lock_guard<std::mutex> lock(m);
    if (cancel.load()) return;
    lastSnapshot = s;
    if (++seen == k) {
      requested = Clock::now();
      runsAtRequest = dm::ForwardModel::solverRuns();
      cancel = true;
    }
  };
  if constexpr (std::is_same_v<Snapshot, dm::ThesisSnapshot>)
    p.thesisSnapshot = onSnapshot;
  else
    p.optimizerSnapshot = onSnapshot;
  run(p);
  EXPECT_TRUE(cancel.load()) << "the run finished before the cancel request";
  return {std::chrono::duration<double>(Clock::now() - requested).count(),
          dm::ForwardModel::solverRuns() - runsAtRequest};
}

TEST(MatchCancel, OptimizerStopsQuicklyWithTheLastAcceptedParameters) {
  const dm::BlowSignals b = blow();
  const dm::ForwardModel model(b);
  const dm::SoilParameters start = dm::ThesisRoutine(model).run().solution.soil;
  dm::OptimizerResult result;
  dm::OptimizerSnapshot last;
  const CancelCost cost = cancelAfterSnapshots(
      3, [&](const dm::Progress& p) { result = dm::Optimizer(model).run(start, &p); }, last);
  std::printf("optimizer cancel latency %.1f ms, %ld solver runs after the request\n", 1e3 * cost.latency_s,
              cost.solverRunsAfter);
  EXPECT_LE(cost.solverRunsAfter, 2);
  EXPECT_EQ(result.status, dm::OptimizerStatus::Cancelled);
  ASSERT_TRUE(valid(result.solution.soil));
  const dm::OptimizerSnapshot& snap = last;
  EXPECT_TRUE(result.solution.soil.ultimate_N.isApprox(snap.soil.ultimate_N, 1e-12));
  EXPECT_TRUE(result.solution.soil.damping_Nspm.isApprox(snap.soil.damping_Nspm, 1e-12));
}

// Issue #16 defect: a fit stopped by its time limit gave a capacity range collapsed to a point, which
// excluded the truth. An unconverged fit says so in its status and gives no range (null in the JSON).
TEST(MatchCancel, TimeLimitSaysUnconvergedAndGivesNoRange) {
  const dm::BlowSignals b = blow();
  const dm::ForwardModel model(b);
  const dm::SoilParameters start = dm::ThesisRoutine(model).run().solution.soil;
  dm::OptimizerParams p;
  p.timeLimit_s = 0.02;  // a few forward runs
  const dm::OptimizerResult r = dm::Optimizer(model, p).run(start);
  EXPECT_EQ(r.status, dm::OptimizerStatus::TimeLimit);
  EXPECT_NE(r.stopReason.find("time limit of 0.02 s reached before convergence"), std::string::npos) << r.stopReason;
  EXPECT_EQ(r.solution.capacityRange_N[0], 0.0);
  EXPECT_EQ(r.solution.capacityRange_N[1], 0.0);
  EXPECT_EQ(r.solution.toeRange_N[1], 0.0);
  EXPECT_EQ(r.solution.shaftRange_N[1], 0.0);
  EXPECT_GT(r.solution.capacity(), 0.0) << "the best parameters so far are kept";
  dm::MatchRequest req;
  req.optimizer.timeLimit_s = 0.02;
  const dm::MatchReport rep = dm::matchBlow(b, req);
  EXPECT_NE(rep.statusMessage.find("before convergence"), std::string::npos) << rep.statusMessage;
  EXPECT_EQ(rep.status, dm::MatchStatus::TimeLimit);
  const nlohmann::json j = dm::matchReportToJson(rep, b);
  EXPECT_TRUE(j.at("capacity_range_N").is_null());
  EXPECT_TRUE(j.at("toe_range_N").is_null());
}

TEST(MatchCancel, ThesisRoutineStopsQuicklyWithACompleteState) {
  const dm::BlowSignals b = blow();
  const dm::ForwardModel model(b);
  dm::ThesisResult result;
  dm::ThesisSnapshot last;
  const CancelCost cost = cancelAfterSnapshots(
      4, [&](const dm::Progress& p) { result = dm::ThesisRoutine(model).run(&p); }, last);
  std::printf("thesis routine cancel latency %.1f ms, %ld solver runs after the request\n", 1e3 * cost.latency_s,
              cost.solverRunsAfter);
  EXPECT_LE(cost.solverRunsAfter, 2);
  EXPECT_TRUE(result.cancelled);
  EXPECT_TRUE(valid(result.solution.soil));
  EXPECT_GT(result.solution.shearTotal(), 0.0);
}

TEST(MatchCancel, ThesisRoutinePostsLiveSnapshots) {
  const dm::BlowSignals b = blow();
  const dm::ForwardModel model(b);
  int snapshots = 0;
  int lastCycle = 0;
  dm::Progress p;
  p.thesisSnapshot = [&](const dm::ThesisSnapshot& snap) {
    EXPECT_EQ(snap.errorDelta.size(), snap.t.size());
    lastCycle = snap.cycle;
    ++snapshots;
  };
  const dm::ThesisResult r = dm::ThesisRoutine(model).run(&p);
  EXPECT_GE(snapshots, 3);
  EXPECT_GE(lastCycle, 1);
  EXPECT_FALSE(r.cancelled);
}

}  // namespace

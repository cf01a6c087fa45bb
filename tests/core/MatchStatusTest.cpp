// MatchReport::status (issue #17): an enum, one value per stopping criterion, plus a message. Every value has
// a message that names its criterion, the values say different things (three optimizer stops used to say the
// same), the engine's messages name the criterion of the status they come with, and the match JSON keeps its
// `status` text and adds the `termination` identifier.

#include <gtest/gtest.h>

#include <cstddef>
#include <iterator>
#include <set>
#include <string>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/MatchReportJson.h"
#include "match/MatchStatus.h"
#include "match/Optimizer.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

dm::BlowSignals f60() { return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv"))); }

::testing::AssertionResult namesItsCriterion(const dm::MatchReport& r) {
  const std::string c = dm::criterion(r.status);
  if (r.statusMessage.find(c) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "status " << dm::toString(r.status) << ": '" << r.statusMessage
                                       << "' does not name '" << c << "'";
}

TEST(MatchStatus, EveryValueHasANonEmptyMessageNamingItsCriterion) {
  std::set<std::string> ids, criteria, messages;
  for (const dm::MatchStatus s : dm::kMatchStatuses) {
    const std::string id = dm::toString(s);
    const std::string c = dm::criterion(s);
    const std::string m = dm::describe(s);
    EXPECT_FALSE(id.empty());
    EXPECT_NE(id, "unknown");
    EXPECT_FALSE(c.empty()) << id;
    EXPECT_NE(c, "unknown") << id;
    EXPECT_NE(m.find(c), std::string::npos) << id << ": '" << m << "' does not name '" << c << "'";
    EXPECT_GT(m.size(), c.size()) << id << ": the message says no more than the criterion's name";
    ids.insert(id);
    criteria.insert(c);
    messages.insert(m);
  }
  const std::size_t n = std::size(dm::kMatchStatuses);
  EXPECT_EQ(ids.size(), n);
  EXPECT_EQ(criteria.size(), n);
  EXPECT_EQ(messages.size(), n) << "two stopping criteria say the same";
  // kMatchStatuses lists the values 0..n-1 in order, and there is none after them.
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(static_cast<std::size_t>(dm::kMatchStatuses[k]), k);
  EXPECT_STREQ(dm::toString(static_cast<dm::MatchStatus>(n)), "unknown");
}

TEST(MatchStatus, OptimizerResultMapsStatusAndTermination) {
  using dm::LeastSquaresTermination;
  using dm::MatchStatus;
  using dm::OptimizerStatus;
  dm::OptimizerResult r;
  const auto mapped = [&](OptimizerStatus s, LeastSquaresTermination t) {
    r.status = s;
    r.termination = t;
    return r.matchStatus();
  };
  EXPECT_EQ(mapped(OptimizerStatus::Converged, LeastSquaresTermination::FunctionTolerance),
            MatchStatus::FunctionTolerance);
  EXPECT_EQ(mapped(OptimizerStatus::Converged, LeastSquaresTermination::NoDescentStep), MatchStatus::NoDescentStep);
  EXPECT_EQ(mapped(OptimizerStatus::Converged, LeastSquaresTermination::AllAtBounds), MatchStatus::AllAtBounds);
  EXPECT_EQ(mapped(OptimizerStatus::IterationLimit, LeastSquaresTermination::MaxIterations),
            MatchStatus::IterationLimit);
  EXPECT_EQ(mapped(OptimizerStatus::TimeLimit, LeastSquaresTermination::Stopped), MatchStatus::TimeLimit);
  EXPECT_EQ(mapped(OptimizerStatus::Cancelled, LeastSquaresTermination::Stopped), MatchStatus::Cancelled);
}

TEST(MatchStatus, ThesisRunFinishesAndTheJsonKeepsItsStatusText) {
  const dm::BlowSignals b = f60();
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Thesis;
  const dm::MatchReport rep = dm::matchBlow(b, req);
  EXPECT_EQ(rep.status, dm::MatchStatus::ThesisFinished);
  EXPECT_FALSE(rep.cancelled);
  EXPECT_TRUE(namesItsCriterion(rep));
  const nlohmann::json j = dm::matchReportToJson(rep, b);
  EXPECT_EQ(j.at("status"), "thesis routine finished");
  EXPECT_EQ(j.at("termination"), "thesis_finished");
}

TEST(MatchStatus, AutoRunsNameTheCriterionThatStoppedThem) {
  const dm::BlowSignals b = f60();
  dm::MatchRequest req;
  req.optimizer.maxIterations = 1;
  req.optimizer.restarts = 0;
  req.optimizer.computeRanges = false;
  const dm::MatchReport rep = dm::matchBlow(b, req);
  EXPECT_NE(rep.status, dm::MatchStatus::ThesisFinished);
  EXPECT_NE(rep.status, dm::MatchStatus::Cancelled);
  EXPECT_NE(rep.status, dm::MatchStatus::TimeLimit);
  EXPECT_TRUE(namesItsCriterion(rep));
  const nlohmann::json j = dm::matchReportToJson(rep, b);
  EXPECT_EQ(j.at("status"), rep.statusMessage);
  EXPECT_EQ(j.at("termination"), dm::toString(rep.status));

  req.optimizer.maxIterations = 60;
  req.optimizer.timeLimit_s = 1e-6;  // spent by the first forward run on any machine (0.02 s was not, on a fast one)
  const dm::MatchReport limited = dm::matchBlow(b, req);
  EXPECT_EQ(limited.status, dm::MatchStatus::TimeLimit);
  EXPECT_TRUE(namesItsCriterion(limited));
  EXPECT_EQ(dm::matchReportToJson(limited, b).at("termination"), "time_limit");
}

TEST(MatchStatus, CancelledRunsSaySo) {
  const dm::BlowSignals b = f60();
  dm::Progress p;
  p.isCancelled = [] { return true; };
  for (const dm::MatchMethod method : {dm::MatchMethod::Thesis, dm::MatchMethod::Auto}) {
    dm::MatchRequest req;
    req.method = method;
    const dm::MatchReport rep = dm::matchBlow(b, req, &p);
    EXPECT_EQ(rep.status, dm::MatchStatus::Cancelled) << dm::toString(method);
    EXPECT_TRUE(rep.cancelled) << dm::toString(method);
    EXPECT_TRUE(namesItsCriterion(rep)) << dm::toString(method);
  }
}

}  // namespace

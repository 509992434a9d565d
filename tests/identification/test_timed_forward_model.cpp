// The timing decorator of forward models (identification/timed_forward_model.h): it forwards
// every call unchanged, counts calls and failures (false and thrown), reports the median
// duration, and an identification run reports every forward solve it made.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "identification/identification_run.h"
#include "identification/timed_forward_model.h"

namespace femdem::identification {
namespace {

// outputs = {x0}; x0 < 0 fails, x0 > 100 throws; sleeps x1 milliseconds.
class ScriptedModel final : public ForwardModel {
 public:
  bool evaluate(const std::vector<double>& p, std::vector<double>* out) const override {
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(p[1]));
    if (p[0] > 100) throw std::runtime_error("scripted failure");
    *out = {p[0]};
    return p[0] >= 0;
  }
  int output_size() const override { return 1; }
};

TEST(TimedForwardModel, ForwardsCountsAndTimesEveryCall) {
  const TimedForwardModel m(std::make_shared<ScriptedModel>());
  EXPECT_EQ(m.output_size(), 1);
  std::vector<double> out;
  ASSERT_TRUE(m.evaluate({3.0, 1.0}, &out));
  EXPECT_EQ(out, std::vector<double>{3.0});
  EXPECT_FALSE(m.evaluate({-1.0, 1.0}, &out));
  EXPECT_THROW(m.evaluate({200.0, 30.0}, &out), std::runtime_error);
  const ForwardModelStats s = m.stats();
  EXPECT_EQ(s.calls, 3);
  EXPECT_EQ(s.failures, 2);
  // Sleeps of 1, 1 and 30 ms. A sleep lasts at least its duration, and on a loaded machine
  // arbitrarily longer, so only lower bounds and the order of the statistics are asserted
  // (the median itself is checked on fixed values below).
  EXPECT_GE(s.min_seconds, 1e-3);
  EXPECT_LE(s.min_seconds, s.median_seconds);
  EXPECT_LE(s.median_seconds, s.max_seconds);
  EXPECT_GE(s.max_seconds, 30e-3);
  EXPECT_GE(s.total_seconds, 32e-3);
}

TEST(TimedForwardModel, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median_of({}), 0.0);
  EXPECT_EQ(median_of({3.0}), 3.0);
  EXPECT_EQ(median_of({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median_of({4.0, 1.0, 3.0, 2.0}), 2.5);
}

TEST(TimedForwardModel, IdentificationRunReportsItsForwardSolves) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "format": "femdem-identification", "version": 1,
    "model": {"analytic": "exponential_decay", "amplitude": 1, "rate": 1, "offset": 0,
              "t": [0, 0.5, 1, 1.5, 2, 2.5, 3]},
    "parameters": [{"name": "k", "pointer": "/rate", "lower": 0.1, "upper": 3, "true": 1.2}],
    "measurements": {"synthetic": {"noise": "none"}},
    "objective": "paper_eq1",
    "ga": {"population_size": 4, "max_generations": 2, "seed": 1}
  })");
  const IdentificationProblem p = parse_identification_problem(doc, "decay.json", "");
  const auto model = make_problem_forward_model(p, nullptr);
  const MeasurementData d = prepare_measurements(p, *model);
  const IdentificationReport r = run_identification(p, model, d, RunControls{});
  // At least: the GA's distinct points, the GA's best and the estimate once more each, one
  // trial point per Levenberg-Marquardt iteration, and the covariance's central-difference
  // Jacobian (2 calls for the one parameter).
  ASSERT_TRUE(r.uncertainty.computed);
  EXPECT_GE(r.forward_model.calls, r.ga.stats.evaluations + 2 + r.refinement.iterations + 2);
  EXPECT_EQ(r.forward_model.failures, 0);
  EXPECT_GT(r.forward_model.median_seconds, 0.0);
}

}  // namespace
}  // namespace femdem::identification

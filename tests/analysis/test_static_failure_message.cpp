// When the static solver finds no equilibrium it says why its last Newton attempt failed, not
// only that it stopped (issue 3 review: a dry wall's static run stopped with no reason given).
// A dry block (mu = 0.5) resting on a fixed base under its weight W, pushed sideways at its top
// corner by a force F growing with the load factor. Past the Coulomb limit (F > mu W) there is
// no static equilibrium (the block slides: a mechanism), and the message must name the last
// attempt's failure; well below it (F = 0.25 W, the joint fully closed) Newton converges.
// (At F = 0.3 W, still below mu W, Newton cycles with period 2 at every step size:
// docs/mechanics.md, Section 7.)
#include <gtest/gtest.h>

#include <string>

#include "analysis/simulation.h"
#include "model_builders.h"

namespace femdem {
namespace {

using test::json;

RunResult pushed_block(double force_over_weight) {
  constexpr double kRho = 2000.0, kG = 9.81, kSide = 0.5;  // [kg/m^3], [m/s^2], [m]
  const double weight = kRho * kG * kSide * kSide;         // [N] (unit thickness)
  json m = test::base_model("dry block pushed sideways", 1e9, 0.2, kRho, kG);
  m["blocks"] = json::array({test::block("base", test::rectangle(-1.0, -0.5, 2.0, 0.0)),
                             test::block("block", test::rectangle(0.0, 0.0, kSide, kSide))});
  m["interfaces"] = json::array({{{"name", "dry"}, {"pn", 1e10}, {"pt", 1e10}, {"mu", 0.5}}});
  m["joints"] = {{"default", "dry"}};
  m["boundary_conditions"] = json::array({{{"type", "fixed"}, {"where", {{"blocks", {"base"}}}}}});
  m["loads"] = json::array(
      {{{"type", "nodal"}, {"where", {{"point", {0.0, kSide}}}}, {"force", {force_over_weight * weight, 0.0}}}});
  m["analysis"]["load_steps"] = 4;
  Simulation sim(test::read(m));
  return run(sim, nullptr);
}

TEST(StaticFailureMessage, NamesWhyTheLastNewtonAttemptFailed) {
  const RunResult r = pushed_block(0.8);  // 0.8 W > mu W = 0.5 W
  ASSERT_FALSE(r.success) << r.message;
  EXPECT_NE(r.message.find("no static equilibrium found"), std::string::npos) << r.message;
  // Sliding, the dry joint has no tangential stiffness: the slip is a mechanism of the tangent.
  EXPECT_NE(r.message.find("; last attempt: singular tangent"), std::string::npos) << r.message;
}

TEST(StaticFailureMessage, BelowTheCoulombLimitTheBlockIsInEquilibrium) {
  const RunResult r = pushed_block(0.25);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.steps, 4);  // no step cut
}

}  // namespace
}  // namespace femdem

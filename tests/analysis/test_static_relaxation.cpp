// The static solver's relaxation fallback (static_relaxation.h) on a dry-jointed wall: plain
// Newton cycles between the joints' stick/slip and open/closed branches and fails (before
// the fallback: no equilibrium found at t = 0.5256 after 8 step cuts, 35 s); with it the
// steps converge to the solver's tolerance. (The relaxation alone: test_kinetic_damping.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/simulation.h"
#include "builders/json_model_writer.h"
#include "builders/wall_builder.h"
#include "model/model_reader.h"

namespace femdem {
namespace {

// The TU Eindhoven wall reduced to 3 courses x 0.44 m (2 bricks): 0.8 MPa pre-compression on
// the locked top beam, then 3 mm of horizontal beam displacement, in 50 load steps.
TEST(StaticRelaxation, DryWallReachesTheFullBeamDisplacement) {
  builders::WallOptions o;
  o.reading = builders::WallOptions::Reading::TuEindhoven;
  o.courses = 3;
  o.width = 0.44;
  o.load_steps = 50;
  o.vtk = false;
  Simulation sim(read_model_json(builders::to_model_json(builders::build_wall_model(o, "test")), "wall.json"));
  const RunResult r = run(sim, nullptr);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.steps, 50);  // no step cut
  // The fallback did the work (plain Newton alone fails on this wall, see the header).
  EXPECT_NE(r.message.find("by the relaxation fallback"), std::string::npos) << r.message;

  // Statics at 3 mm (500 times the elastic range): the wall slides along a bed joint, so the
  // beam's horizontal force is mu times the normal force through that joint, which lies
  // between the beam's vertical force (top joint) and that plus the wall's weight (base).
  const History* beam = nullptr;
  for (const History& h : r.histories)
    if (h.name == "beam_reactions") beam = &h;
  ASSERT_NE(beam, nullptr);
  const std::vector<double>& last = beam->rows.back();
  ASSERT_EQ(last.size(), 5u);  // time, ux, uy, fx, fy
  EXPECT_NEAR(last[1], o.max_displacement, 1e-12);
  const double fx = std::abs(last[3]), fy = std::abs(last[4]);
  const double weight = o.rho * o.gravity * 0.44 * 3 * 0.062 * o.thickness;  // [N]
  const double slack = 1e-6 * fx;  // the residual tolerance 1e-8 of the forces, with margin
  EXPECT_GE(fx, o.mu * fy - slack);
  EXPECT_LE(fx, o.mu * (fy + weight) + slack);
}

// The full-size TU Eindhoven wall (80 blocks, 601 equations) to 0.3 mm of beam displacement,
// past the 0.24 mm where plain Newton started failing (before the fallback: t = 1 only after
// 88 steps of bisection, 52 s CPU, in 10 load steps). Now no step cut, and the equilibrium
// does not depend on the step size: 10 and 20 load steps give the same beam force.
TEST(StaticRelaxation, FullDryWallPastThePlainNewtonLimitIsStepSizeIndependent) {
  double fx[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    builders::WallOptions o;
    o.reading = builders::WallOptions::Reading::TuEindhoven;
    o.max_displacement = 3e-4;
    o.load_steps = 10 * (k + 1);
    o.vtk = false;
    Simulation sim(read_model_json(builders::to_model_json(builders::build_wall_model(o, "test")), "wall.json"));
    const RunResult r = run(sim, nullptr);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.steps, o.load_steps);  // no step cut
    EXPECT_NE(r.message.find("by the relaxation fallback"), std::string::npos) << r.message;
    for (const History& h : r.histories)
      if (h.name == "beam_reactions") fx[k] = h.rows.back()[3];
  }
  ASSERT_GT(std::abs(fx[0]), 0.0);
  // Friction makes the solution path-dependent, weakly before any sliding: measured 1.3e-5
  // relative between 10 and 20 steps (and 1e-5 against 88 bisected steps before the fallback).
  EXPECT_NEAR(fx[0], fx[1], 1e-4 * std::abs(fx[1]));
}

}  // namespace
}  // namespace femdem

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

}  // namespace
}  // namespace femdem

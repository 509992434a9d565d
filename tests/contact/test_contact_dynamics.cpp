// Contact in explicit dynamics: a deformable block on a rigid incline, integrated with the
// central-difference scheme (lumped masses, CST triangles, the contact manager committed after
// every step). Above the friction angle the block slides with a = g (sin theta - mu cos theta);
// below it, it sticks; the energy balance closes with the friction work.
#include <gtest/gtest.h>
#include "common/verification_record.h"

#include <array>
#include <cmath>
#include <vector>

#include "contact_test_meshes.h"
#include "mechanics/contact_manager.h"
#include "mechanics/triangle_element.h"

namespace femdem {
namespace {

constexpr double kG = 9.81;  // [m/s^2]

// Ground [-3, 3] x [-0.5, 0] (block 0, fixed) and a moving block (block 1) of CST triangles.
Mesh ground_and_block(double x0, double y0, double x1, double y1) {
  Mesh m;
  test::add_rectangle(m, -3.0, -0.5, 3.0, 0.0);
  test::add_rectangle(m, x0, y0, x1, y1);
  return m;
}

// Stone of E = 1 GPa, nu = 0.2 and density rho, unit thickness.
TriangleMaterial stone(double rho, PlaneKind plane) {
  Material s;
  s.E = 1e9;
  s.nu = 0.2;
  s.rho = rho;
  return TriangleMaterial::from(s, plane, 1.0);
}

// The dry contact between ground and block: penalties 1e10 N/m^3, friction coefficient mu.
ContactManager dry_manager(const Mesh& m, double mu) {
  InterfaceProperties dry;
  dry.pn = 1e10;
  dry.pt = 1e10;
  dry.mu = mu;
  return ContactManager(m, 1.0, ContactSettings{}, {dry}, [](int, int) { return 0; });
}

// The moving block's CST elements: their reference shapes, the lumped nodal masses (indexed by
// global node, zero on the ground), the elastic forces and strain energies at displacement u.
struct BlockElements {
  BlockElements(const Mesh& mesh, const TriangleMaterial& material)
      : m(mesh), mat(material), first(mesh.blocks[1].first_triangle), mass(mesh.num_nodes(), 0.0) {
    for (int t = first; t < m.num_triangles(); ++t) {
      const std::array<int, 3>& tri = m.triangles[t];
      refs.push_back(TriangleReference::from(m.nodes[tri[0]], m.nodes[tri[1]], m.nodes[tri[2]]));
      for (int a = 0; a < 3; ++a) mass[tri[a]] += triangle_lumped_mass(refs.back(), mat);
    }
  }
  int size() const { return static_cast<int>(refs.size()); }
  // Current corner positions of element k.
  Vec6d positions(int k, const Eigen::VectorXd& u) const {
    const std::array<int, 3>& tri = m.triangles[first + k];
    Vec6d x;
    for (int a = 0; a < 3; ++a) x.segment<2>(2 * a) = m.nodes[tri[a]] + u.segment<2>(2 * tri[a]);
    return x;
  }
  double strain_energy(int k, const Eigen::VectorXd& u) const {
    return triangle_strain_energy(refs[k], mat, positions(k, u));
  }
  // Adds every element's internal force at u to f.
  void add_forces(const Eigen::VectorXd& u, Eigen::VectorXd& f) const {
    for (int k = 0; k < size(); ++k) {
      const Vec6d fe = triangle_force<double>(refs[k], mat, positions(k, u));
      const std::array<int, 3>& tri = m.triangles[first + k];
      for (int a = 0; a < 3; ++a) f.segment<2>(2 * tri[a]) += fe.segment<2>(2 * a);
    }
  }
  const Mesh& m;
  TriangleMaterial mat;
  int first;  // the block's first triangle
  std::vector<TriangleReference> refs;
  std::vector<double> mass;
};

struct SlideResult {
  double displacement_along = 0.0;  // slider centroid displacement along the incline (+ uphill) [m]
  double late_displacement = 0.0;   // its change over the last 20 % of the run [m]
  double energy_error = 0.0;        // |E(T) - E(0)| [J], E = kinetic + strain + contact + potential + friction work
  double dissipated = 0.0;          // friction work [J]
};

// alpha: mass-proportional damping [1/s] (nodal force -alpha m v), 0 for the energy check.
SlideResult slide(double theta, double mu, double duration, double alpha = 0.0) {
  // Slider [-0.5, 0.5] x [0, 0.5] on the ground, the whole turned by theta.
  Mesh m = ground_and_block(-0.5, 0.0, 0.5, 0.5);
  for (Vec2& p : m.nodes) p = test::rigid(p, theta, Vec2::Zero());
  const BlockElements slider(m, stone(2000.0, PlaneKind::PlaneStrain));
  const std::vector<double>& mass = slider.mass;
  ContactManager cm = dry_manager(m, mu);

  const int n = m.num_nodes();
  const int first = m.blocks[1].first_node;  // slider nodes [first, n); ground nodes fixed
  const Vec2 gravity(0.0, -kG);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * n), v = u, v_half = u, f_int = u;
  // Stable step: contact omega = sqrt(k_max / m_min) ~ 5e3 rad/s, element c / h ~ 1.6e3 1/s.
  const double dt = 2e-5;

  auto energy = [&](const Eigen::VectorXd& vel) {
    double e = cm.energies().elastic + cm.energies().dissipated;
    for (int i = first; i < n; ++i) {
      e += 0.5 * mass[i] * vel.segment<2>(2 * i).squaredNorm();
      e -= mass[i] * gravity.dot(m.nodes[i] + Vec2(u(2 * i), u(2 * i + 1)));
    }
    for (int k = 0; k < slider.size(); ++k) e += slider.strain_energy(k, u);
    return e;
  };
  auto accelerations = [&](Eigen::VectorXd& acc) {
    f_int.setZero();
    cm.add_internal_force(u, f_int, nullptr);
    slider.add_forces(u, f_int);
    acc.setZero(2 * n);
    for (int i = first; i < n; ++i)
      acc.segment<2>(2 * i) = gravity - f_int.segment<2>(2 * i) / mass[i] - alpha * v_half.segment<2>(2 * i);
  };

  auto along = [&]() {
    Vec2 mean = Vec2::Zero();
    for (int i = first; i < n; ++i) mean += u.segment<2>(2 * i);
    return (mean / (n - first)).dot(Vec2(std::cos(theta), std::sin(theta)));
  };

  // Central differences: v_{n+1/2} = v_{n-1/2} + dt a_n, u_{n+1} = u_n + dt v_{n+1/2}; the
  // damping force uses v_{n-1/2}.
  Eigen::VectorXd acc(2 * n);
  accelerations(acc);
  const double e0 = energy(v);
  v_half = v + 0.5 * dt * acc;
  const int steps = static_cast<int>(std::lround(duration / dt));
  double along_late = 0.0;
  for (int s = 0; s < steps; ++s) {
    if (s == steps - steps / 5) along_late = along();
    cm.commit();  // the forces of u_n are accepted
    u += dt * v_half;
    accelerations(acc);
    v = v_half + 0.5 * dt * acc;  // velocity at the integer step, for the energy
    v_half += dt * acc;
  }
  SlideResult r;
  r.energy_error = std::abs(energy(v) - e0);
  cm.commit();
  r.dissipated = cm.energies().dissipated;
  r.displacement_along = along();
  r.late_displacement = r.displacement_along - along_late;
  return r;
}

TEST(ContactDynamics, BlockSlidesDownAnInclineAtTheFrictionLimitedAcceleration) {
  const double theta = 30.0 * M_PI / 180.0, mu = 0.3, T = 0.25;
  const SlideResult r = slide(theta, mu, T);  // undamped, for the energy balance
  const double a = kG * (std::sin(theta) - mu * std::cos(theta));
  const double expected = -0.5 * a * T * T;  // downhill = -x'
  // The normal penalty rings (the block is dropped with zero gap): the normal force, hence the
  // friction, oscillates around m g cos(theta) at ~1 kHz and averages out over 0.25 s; the
  // block also rocks a little. Allowed 1 % (measured 0.04 %).
  test::record_accuracy("contact_incline.displacement", std::abs(r.displacement_along / expected - 1.0),
                        0.01, "x = a t^2 / 2, a = g (sin(theta) - mu cos(theta))");
  EXPECT_NEAR(r.displacement_along, expected, 0.01 * std::abs(expected));
  // Friction work mu m g cos(theta) s, within the same 1 % (measured 0.3 %); the energy balance
  // closes to 1e-3 of it (measured 1.1e-4: central differences conserve a shadow energy, the
  // friction work is a backward-Euler sum).
  const double mass = 2000.0 * 0.5;
  EXPECT_NEAR(r.dissipated, mu * mass * kG * std::cos(theta) * std::abs(expected), 0.01 * r.dissipated);
  EXPECT_LT(r.energy_error, 1e-3 * r.dissipated);
}

TEST(ContactDynamics, BlockSticksBelowTheFrictionAngle) {
  const double theta = 10.0 * M_PI / 180.0, mu = 0.3, T = 0.2;
  // Dropped with zero gap, the block rings on its penalty springs; while the normal force swings
  // below m g sin(theta) / mu it creeps a little. Mass damping (400 1/s: time constant 5 ms)
  // lets the ringing die out; then it must stick.
  const SlideResult r = slide(theta, mu, T, 400.0);
  const double free_slide = 0.5 * kG * std::sin(theta) * T * T;  // 0.034 m without friction
  EXPECT_LT(std::abs(r.displacement_along), 1e-3 * free_slide);  // measured 2.3e-6 m = 7e-5
  // Last 40 ms: the elastic slip of the tangential penalty, m g sin(theta) / (pt L t) ~ 2e-7 m,
  // is reached; any residual motion is round-off-level creep.
  EXPECT_LT(std::abs(r.late_displacement), 1e-9);
}

// Oblique landing without gravity: a block moving at (vx, -vy) onto the fixed ground, fast
// enough along it that every contact point slides throughout the impact. Each contact then
// carries exactly mu |tn| against the motion, so the tangential impulse is mu times the normal
// one: Delta p_x = -mu Delta p_y (Coulomb's law integrated over the impact, the rigid-body
// impact theory of Routh; Brach, Mechanical Impact Dynamics, Wiley 1991, ch. 3). With central
// differences the identity holds step by step, to round-off, provided that every contact carries
// its friction from the increment in which it closes: anchoring a closing contact at its current
// projection instead loses w mu |tn| dt per corner (0.8 % of the tangential impulse here).
TEST(ContactDynamics, SlidingLandingTransfersMuTimesTheNormalImpulse) {
  const Mesh m = ground_and_block(0.0, 1e-6, 0.5, 0.25);  // 1 micrometre above the ground
  const BlockElements block(m, stone(2500.0, PlaneKind::PlaneStress));
  const std::vector<double>& mass = block.mass;
  const double mu = 0.5;
  ContactManager cm = dry_manager(m, mu);
  const int n = m.num_nodes(), first = m.blocks[1].first_node;
  const double vx = 1.0, vy = 0.1;  // [m/s]; tangential impulse <= 2 mu m vy = 0.1 m vx
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * n), v = u, f = u;
  for (int i = first; i < n; ++i) v.segment<2>(2 * i) = Vec2(vx, -vy);
  auto momentum = [&]() {
    Vec2 p = Vec2::Zero();
    for (int i = first; i < n; ++i) p += mass[i] * v.segment<2>(2 * i);
    return p;
  };
  const Vec2 p0 = momentum();
  // dt = 5e-5 s: about a tenth of the contact period 2 pi sqrt(m / (pn w)) ~ 2 ms (stable).
  const double dt = 5e-5;
  bool touched = false;
  int steps = 0, stuck = 0;
  for (; steps < 4000; ++steps) {  // leapfrog: v holds v_{n+1/2}
    f.setZero();
    cm.add_internal_force(u, f, nullptr);
    touched = touched || cm.num_penetrating() > 0;
    if (touched && cm.contacts().empty()) break;  // rebounded and clear of the ground
    for (const ContactRecord& r : cm.contacts()) stuck += r.gap < 0.0 && !r.slipping ? 1 : 0;
    block.add_forces(u, f);
    cm.commit();
    for (int i = first; i < n; ++i) {
      v.segment<2>(2 * i) -= dt * f.segment<2>(2 * i) / mass[i];
      u.segment<2>(2 * i) += dt * v.segment<2>(2 * i);
    }
  }
  ASSERT_TRUE(touched);
  ASSERT_LT(steps, 4000) << "the block did not leave the ground";
  EXPECT_EQ(stuck, 0) << "contact evaluations in stick (a closing contact without friction)";
  const Vec2 dp = momentum() - p0;
  EXPECT_GT(dp.y(), 1.5 * p0.norm() * vy / std::hypot(vx, vy));  // it bounced (penalty: nearly elastic)
  // Round-off of the summed forces over ~100 steps: 1e-9 of the impulse.
  EXPECT_NEAR(dp.x(), -mu * dp.y(), 1e-9 * dp.y());
}

}  // namespace
}  // namespace femdem

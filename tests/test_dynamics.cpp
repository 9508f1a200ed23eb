// The engine against closed forms: collisions, terminal speed, inclines, rolling, conservation laws,
// pedestrian alignment.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "exitflow/contacts.hpp"
#include "exitflow/laws/helbing.hpp"
#include "exitflow/laws/hertz_mindlin.hpp"
#include "exitflow/laws/spring_dashpot.hpp"
#include "helpers.hpp"

using namespace exitflow;
using exitflow::test::run_for;

namespace {

struct Measured {
  double e, t_c;
};

// Two equal disks (d = 0.36 m) meet head on at relative speed 1 m/s, no gravity. The contact starts
// and ends where the overlap delta = d - |x1 - x2| changes sign (linear interpolation between steps).
// `phase` in [0, 1) shifts the moment of first contact within a time step.
Measured head_on(bool clamp, double phase) {
  // gap 0.0031 m closes at 1 m/s in 3.1 ms; the phase adds up to one default step (t_c / 50 = 0.45 ms)
  const double gap = 0.0031 + phase * 0.00045;
  World w(test::scene(fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
contact: {{clamp_normal: {}, mu: 0.3}}
bodies:
  - {{x: {}, y: 0, vx: 0.5, diameter: 0.36}}
  - {{x: 0.2, y: 0, vx: -0.5, diameter: 0.36}}
)",
                                  clamp ? "true" : "false", -0.16 - gap)));
  Bodies& b = w.bodies();
  const double d = 0.36;
  double t_on = -1, t_off = -1, prev = d - (b.x[1] - b.x[0]);
  for (int k = 0; k < 200000 && t_off < 0; ++k) {
    w.step();
    const double delta = d - (b.x[1] - b.x[0]);
    const double t = w.time();
    if (prev <= 0 && delta > 0) t_on = t - w.dt() * delta / (delta - prev);
    if (t_on >= 0 && prev > 0 && delta <= 0) t_off = t - w.dt() * delta / (delta - prev);
    prev = delta;
  }
  run_for(w, 0.01);
  return {(b.vx[1] - b.vx[0]) / 1.0, t_off - t_on};
}

void place_on_incline(double angle_deg, bool fixed_rotation, double& x, double& y, std::string& yaml) {
  // Incline through the origin going down to the right; the disk rests on it at its equilibrium
  // overlap m g cos(theta) / k_n.
  const double th = angle_deg * M_PI / 180, r = 0.18, m = 1000 * M_PI * r * r;
  const double delta = m * 1.0 * std::cos(th) / 1.0e6;
  const Vec2 normal{std::sin(th), std::cos(th)};
  x = (r - delta) * normal.x;
  y = (r - delta) * normal.y;
  yaml = fmt::format(R"(
kind: explicit
driving: {{g: 1.0, v0: .inf}}
contact: {{mu: 0.3}}
walls:
  - {{x1: {}, y1: {}, x2: {}, y2: {}}}
bodies:
  - {{x: {}, y: {}, diameter: 0.36, fixed_rotation: {}}}
)",
                     -20 * std::cos(th), 20 * std::sin(th), 20 * std::cos(th), -20 * std::sin(th), x, y,
                     fixed_rotation ? "true" : "false");
}

double distance_down_slope(const World& w, double x0, double y0, double angle_deg) {
  const double th = angle_deg * M_PI / 180;
  return (w.bodies().x[0] - x0) * std::cos(th) - (w.bodies().y[0] - y0) * std::sin(th);
}

// The tangential spring needs a fraction of a millimetre of slip to reach the Coulomb limit, so a
// sliding body's acceleration is measured from its velocities at 1 s and 3 s, after that start.
double acceleration_down_slope(World& w, double angle_deg) {
  const double th = angle_deg * M_PI / 180;
  const Vec2 down{std::cos(th), -std::sin(th)};
  run_for(w, 1.0);
  const double v1 = dot({w.bodies().vx[0], w.bodies().vy[0]}, down);
  run_for(w, 2.0);
  const double v3 = dot({w.bodies().vx[0], w.bodies().vy[0]}, down);
  return (v3 - v1) / 2.0;
}

}  // namespace

TEST(Collision, HeadOnRestitutionAndContactTimeMatchClosedForm) {
  const double m_ij = 0.5 * 1000 * M_PI * 0.18 * 0.18;
  const Collision cf = spring_dashpot(1e6, 40).collision(m_ij, false);
  // At the default dt, for every onset phase within the step (no lucky phase).
  for (double phase = 0; phase < 1; phase += 0.1) {
    const Measured got = head_on(false, phase);
    EXPECT_NEAR(got.e, cf.restitution, 0.01 * cf.restitution) << "phase " << phase;
    EXPECT_NEAR(got.t_c, cf.t_c, 0.01 * cf.t_c) << "phase " << phase;
  }
  // The paper's claim e = 0.3 is not what k_n = 1e6 N/m, gamma_n = 40 1/s give for these masses.
  EXPECT_GT(cf.restitution, 0.6);
  EXPECT_LT(cf.restitution, 0.7);
}

TEST(Collision, ClampedNormalForceMatchesItsClosedForm) {
  const double m_ij = 0.5 * 1000 * M_PI * 0.18 * 0.18;
  const Collision cf = spring_dashpot(1e6, 40).collision(m_ij, true);
  const Collision plain = spring_dashpot(1e6, 40).collision(m_ij, false);
  EXPECT_GT(cf.restitution, plain.restitution);  // no attractive phase: a little more elastic
  for (double phase = 0; phase < 1; phase += 0.1) {
    const Measured got = head_on(true, phase);
    EXPECT_NEAR(got.e, cf.restitution, 0.01 * cf.restitution) << "phase " << phase;
  }
}

// contact.restitution (laws/spring_dashpot.hpp): each pair's gamma_n from its own m_ij, so that every
// head-on contact has the target e. Two disks of diameters d1, d2 and density rho meet head on at
// relative speed 1 m/s, no gravity, or (d2 = 0) one meets an upright wall at 1 m/s; `contact` is the
// scene's contact section; steps_per_tc: the time step (integration.steps_per_tc). Returns e, the
// relative speed after over before, 0.5 s after they met (free flight by then: the slowest contact
// here lasts 0.06 s).
namespace {
double bounce(const std::string& contact, double rho, double d1, double d2, double steps_per_tc = 70) {
  const std::string second =
      d2 > 0 ? fmt::format("  - {{x: {}, y: 0, vx: -0.5, diameter: {}}}\n", 0.5 * d2 + 0.002, d2) : "";
  World w(test::scene(fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
particles: {{density: {}}}
contact: {}
integration: {{steps_per_tc: {}}}
walls: [{{x1: {}, y1: -1, x2: {}, y2: 1}}]
bodies:
  - {{x: {}, y: 0, vx: {}, diameter: {}}}
{})",
                                  rho, contact, steps_per_tc, d2 > 0 ? 5.0 : 0.0, d2 > 0 ? 5.0 : 0.0, -0.5 * d1 - 0.002,
                                  d2 > 0 ? 0.5 : 1.0, d1, second)));
  run_for(w, 0.5);
  const Bodies& b = w.bodies();
  return d2 > 0 ? b.vx[1] - b.vx[0] : -b.vx[0];
}
double disk_mass(double rho, double d) { return rho * M_PI * 0.25 * d * d; }
// The closed form the law inverts: gamma_n = 2 omega0 L / sqrt(pi^2 + L^2), L = -ln e.
double gamma_for(double e, double k_n, double m_ij) {
  const double L = -std::log(e);
  return 2 * std::sqrt(k_n / m_ij) * L / std::sqrt(M_PI * M_PI + L * L);
}
SpringDashpot with_restitution(double e, bool clamp = false) {
  ContactParams p;
  p.coefficients = {{"restitution", e}};
  p.clamp_normal = clamp;
  return SpringDashpot(p);
}
}  // namespace

// Pairs of masses 15, 51 and 153 kg (m_ij; densities 300, 1000, 3000), unclamped and clamped: the
// target within the integration error. That is first order in dt and grows with the damping: the
// dashpot's force jumps to m_ij gamma_n v at the touch, so where in a step the contact starts and ends
// matters by about gamma_n dt. Measured for e = 0.3 at these masses: -3.0 % to +0.5 % at the default
// step t_c/70, within 0.33 % at t_c/700 (0.07 % at t_c/2800); for e = 0.8 within 0.2 % at t_c/70.
// Tolerances: 4 % at t_c/70, 0.5 % at t_c/700. dt follows each scene's t_c, so gamma_n dt is the same
// at every mass: only the phase differs.
TEST(Restitution, HeadOnPairsOfEveryMassHaveTheTarget) {
  for (const double e : {0.3, 0.8})
    for (const bool clamp : {false, true})
      for (const double rho : {300.0, 1000.0, 3000.0}) {
        const std::string contact = fmt::format("{{restitution: {}, clamp_normal: {}}}", e, clamp);
        const std::string what = fmt::format("e {}, clamped {}, density {}", e, clamp, rho);
        EXPECT_NEAR(bounce(contact, rho, 0.36, 0.36), e, 0.04 * e) << what;
        EXPECT_NEAR(bounce(contact, rho, 0.36, 0.36, 700), e, 0.005 * e) << what << ", t_c/700";
      }
}

// A polydisperse scene: each pair its own gamma_n. Pairs (0.3 m, 0.3 m) and (0.3 m, 0.45 m), and each
// disk against a wall (m_ij = m_i), against the closed form, then simulated.
TEST(Restitution, EachPairAndEachWallContactHasItsOwnGammaN) {
  const SpringDashpot law = with_restitution(0.3);
  const double m1 = disk_mass(1000, 0.3), m2 = disk_mass(1000, 0.45);
  double gamma[4];
  int k = 0;
  for (const double m_ij : {0.5 * m1, m1 * m2 / (m1 + m2), m1, m2}) {
    const Collision c = law.collision(m_ij);
    EXPECT_NEAR(c.gamma_n, gamma_for(0.3, 1e6, m_ij), 1e-12 * c.gamma_n) << "m_ij " << m_ij;
    EXPECT_NEAR(c.restitution, 0.3, 1e-12) << "m_ij " << m_ij;
    EXPECT_EQ(c.gamma_n, law.damping_normal(1 / m_ij, 0.0));  // the time step's rate
    gamma[k++] = c.gamma_n;
  }
  EXPECT_NEAR(gamma[0] / gamma[1], std::sqrt(m1 * m2 / (m1 + m2) / (0.5 * m1)), 1e-12);  // gamma_n ~ m_ij^(-1/2)
  // One gamma_n for both pairs (the first's) would miss the target for the second.
  EXPECT_GT(std::abs(spring_dashpot(1e6, gamma[0]).collision(m1 * m2 / (m1 + m2)).restitution - 0.3), 0.02);
  // Simulated at t_c/700, within 0.5 % (HeadOnPairsOfEveryMassHaveTheTarget).
  EXPECT_NEAR(bounce("{restitution: 0.3}", 1000, 0.3, 0.3, 700), 0.3, 0.0015);
  EXPECT_NEAR(bounce("{restitution: 0.3}", 1000, 0.3, 0.45, 700), 0.3, 0.0015);
  EXPECT_NEAR(bounce("{restitution: 0.3}", 1000, 0.3, 0, 700), 0.3, 0.0015);
  EXPECT_NEAR(bounce("{restitution: 0.3}", 1000, 0.45, 0, 700), 0.3, 0.0015);
  // exitflow show's spread (collision_spread): the lightest and heaviest pair and wall contact.
  World w(test::scene(R"(
kind: explicit
driving: {g: 0, v0: .inf}
contact: {restitution: 0.3}
bodies: [{x: 0, y: 0, diameter: 0.3}, {x: 1, y: 0, diameter: 0.45}, {x: 2, y: 0, diameter: 0.3}]
)"));
  const CollisionSpread sp = collision_spread(w.params(), w.contact_law(), w.bodies());
  EXPECT_NEAR(sp.m_ij[0], 0.5 * m1, 1e-12 * m1);
  EXPECT_NEAR(sp.m_ij[1], 0.5 * m2, 1e-12 * m2);
  EXPECT_NEAR(sp.gamma_n[0], gamma_for(0.3, 1e6, 0.5 * m2), 1e-12 * gamma[0]);
  EXPECT_NEAR(sp.gamma_n[1], gamma[0], 1e-12 * gamma[0]);
  EXPECT_NEAR(sp.wall_gamma_n[0], gamma[3], 1e-12 * gamma[0]);
  EXPECT_NEAR(sp.wall_gamma_n[1], gamma[2], 1e-12 * gamma[0]);
  for (const auto& r : {sp.restitution, sp.wall_restitution}) {
    EXPECT_NEAR(r[0], 0.3, 1e-12);
    EXPECT_NEAR(r[1], 0.3, 1e-12);
  }
}

// The ends: e = 1 is no damping (gamma_n = 0, elastic), e = 0 critical damping (gamma_n = 2 omega0:
// the pair does not part, the closed form's e is 0); clamped, g = gamma_n/omega0 solved so that the
// clamped closed form gives the target, up to just above its lowest value e^-2.
TEST(Restitution, TheEndsOfTheRange) {
  const double m_ij = 0.5 * disk_mass(1000, 0.36);
  EXPECT_EQ(with_restitution(1.0).collision(m_ij).gamma_n, 0.0);
  EXPECT_EQ(with_restitution(1.0).collision(m_ij).restitution, 1.0);
  EXPECT_NEAR(bounce("{restitution: 1}", 1000, 0.36, 0.36), 1.0, 1e-3);
  const Collision critical = with_restitution(0.0).collision(m_ij);
  EXPECT_NEAR(critical.gamma_n, 2 * std::sqrt(1e6 / m_ij), 1e-12 * critical.gamma_n);
  EXPECT_EQ(critical.restitution, 0.0);
  EXPECT_NEAR(bounce("{restitution: 0}", 1000, 0.36, 0.36), 0.0, 0.01);
  for (const double e : {0.1354, 0.2, 0.6, 0.99, 1.0}) {
    const SpringDashpot law = with_restitution(e, true);
    EXPECT_NEAR(law.collision(m_ij).restitution, e, 1e-9) << "clamped, e " << e;
    EXPECT_LT(law.g, 2.0);
    EXPECT_GE(law.g, with_restitution(e).g) << "the clamped law needs more damping, e " << e;
  }
  EXPECT_NEAR(SpringDashpot::kClampedRestitutionMin, std::exp(-2.0), 1e-16);
}

// contact.damping_mass: particle, the dashpot with the pair's mean mass (m for equal disks: twice
// m_ij, so twice the damping), against the closed form with that mass: e = 0.39 for the paper's
// k_n = 1e6 N/m, gamma_n = 40 1/s and 0.36 m disks (0.64 with m_ij), simulated at t_c/700 within
// 0.5 % (1.1 % low at t_c/70: Restitution.HeadOnPairsOfEveryMassHaveTheTarget). Against a wall the
// mass is m_i either way: the same bits. Hertz-Mindlin's dashpot takes it too (its own head-on
// solution, within 0.5 % at the default step as in HertzMindlin.*).
TEST(DampingMass, ParticleMassGivesItsClosedForm) {
  const double m = disk_mass(1000, 0.36), m1 = disk_mass(1000, 0.3), m2 = disk_mass(1000, 0.45);
  const SpringDashpot law = spring_dashpot(1e6, 40);
  const Collision equal = law.collision(0.5 * m, m, false);
  EXPECT_NEAR(equal.restitution, spring_dashpot(1e6, 80).collision(0.5 * m).restitution, 1e-12);
  EXPECT_NEAR(equal.restitution, 0.392, 0.001);
  EXPECT_NEAR(bounce("{damping_mass: particle}", 1000, 0.36, 0.36, 700), equal.restitution, 0.005 * equal.restitution);
  const double m_ij = m1 * m2 / (m1 + m2);
  const Collision mixed = law.collision(m_ij, 0.5 * (m1 + m2), false);
  EXPECT_NEAR(bounce("{damping_mass: particle}", 1000, 0.3, 0.45, 700), mixed.restitution, 0.005 * mixed.restitution);
  EXPECT_EQ(bounce("{damping_mass: particle}", 1000, 0.36, 0), bounce("{damping_mass: reduced}", 1000, 0.36, 0));
  ContactParams cp;
  cp.law = "hertz_mindlin";
  const Collision hertz = make_contact_law(cp)->collision(0.5 * m, m, false);
  EXPECT_LT(hertz.restitution, make_contact_law(cp)->collision(0.5 * m).restitution - 0.05);
  EXPECT_NEAR(bounce("{law: hertz_mindlin, damping_mass: particle}", 1000, 0.36, 0.36), hertz.restitution,
              0.005 * hertz.restitution);
}

TEST(Driving, TerminalSpeedAndRelaxationTime) {
  World w(test::scene(R"(
kind: explicit
driving: {g: 1.0, v0: 6.0}
bodies: [{x: 0, y: 0, diameter: 0.36}]
)"));
  run_for(w, 6.0);  // about one relaxation time tau = v0/g; compared at the time actually reached
  EXPECT_NEAR(-w.bodies().vy[0], 6.0 * (1 - std::exp(-w.time() / 6.0)), 1e-4);
  run_for(w, 60.0);
  EXPECT_NEAR(-w.bodies().vy[0], 6.0, 1e-3);
  EXPECT_NEAR(w.bodies().vx[0], 0.0, 1e-12);
}

TEST(Incline, NonRotatingBlockSticksBelowFrictionAngle) {
  double x0, y0;
  std::string yaml;
  place_on_incline(10.0, true, x0, y0, yaml);  // tan 10 deg = 0.18 < mu = 0.3
  World w(test::scene(yaml));
  // With gamma_t = 0 the block rings on its tangential spring (amplitude m g sin(theta) / k_t, about
  // 0.2 mm) without creeping: the displacement stays bounded and does not grow.
  run_for(w, 3.0);
  const double s3 = distance_down_slope(w, x0, y0, 10.0);
  EXPECT_LT(std::abs(s3), 1e-3);
  run_for(w, 3.0);
  EXPECT_LT(std::abs(distance_down_slope(w, x0, y0, 10.0)), 1e-3);
  EXPECT_LT(std::hypot(w.bodies().vx[0], w.bodies().vy[0]), 1e-2);
}

TEST(Incline, NonRotatingBlockSlidesAboveFrictionAngle) {
  double x0, y0;
  std::string yaml;
  place_on_incline(30.0, true, x0, y0, yaml);
  World w(test::scene(yaml));
  const double th = 30.0 * M_PI / 180;
  const double a = 1.0 * (std::sin(th) - 0.3 * std::cos(th));
  EXPECT_NEAR(acceleration_down_slope(w, 30.0), a, 0.01 * a);
  EXPECT_GT(distance_down_slope(w, x0, y0, 30.0), 0.5 * a * 9 * 0.99);
}

TEST(Incline, DiskRollsWithoutSlip) {
  double x0, y0;
  std::string yaml;
  place_on_incline(10.0, false, x0, y0, yaml);  // tan 10 deg < 3 mu: rolling without slip
  World w(test::scene(yaml));
  const double t = 3.0;
  run_for(w, t);
  const double a = 2.0 / 3.0 * std::sin(10.0 * M_PI / 180);
  EXPECT_NEAR(distance_down_slope(w, x0, y0, 10.0), 0.5 * a * t * t, 0.01 * 0.5 * a * t * t);
  // no slip: v = -omega r
  const double v = std::hypot(w.bodies().vx[0], w.bodies().vy[0]);
  EXPECT_NEAR(v, -w.bodies().w[0] * 0.18, 0.01 * v);
}

namespace {
// A square sphero-polygon (flat face down) on the incline of place_on_incline.
std::string square_on_incline(double angle_deg, bool fixed_rotation, double& x0, double& y0) {
  const double th = angle_deg * M_PI / 180;
  const Shape s = polygon_from_diameter(0.36, 4, 0.25, true);
  const double m = 1000 * area(s), delta = m * std::cos(th) / 1.0e6;
  const double lift = s.h * std::cos(M_PI / 4) + s.r - delta;  // apothem + rounding - overlap
  x0 = lift * std::sin(th);
  y0 = lift * std::cos(th);
  return fmt::format(R"(
kind: explicit
driving: {{g: 1.0, v0: .inf}}
contact: {{mu: 0.3}}
walls: [{{x1: {}, y1: {}, x2: {}, y2: {}}}]
bodies: [{{x: {}, y: {}, theta: {}, diameter: 0.36, sides: 4, rounding: 0.25, fixed_rotation: {}}}]
)",
                     -20 * std::cos(th), 20 * std::sin(th), 20 * std::cos(th), -20 * std::sin(th), x0, y0,
                     M_PI / 4 - th, fixed_rotation ? "true" : "false");
}
}  // namespace

TEST(Incline, SquareSpheroPolygonSticksWithoutTippingBelowFrictionAngle) {
  double x0, y0;
  World w(test::scene(square_on_incline(10.0, false, x0, y0)));
  run_for(w, 3.0);
  EXPECT_LT(std::abs(distance_down_slope(w, x0, y0, 10.0)), 1e-3);
  EXPECT_LT(std::abs(w.bodies().th[0] - (M_PI / 4 - 10.0 * M_PI / 180)), 1e-3);  // it does not tip or roll
}

TEST(Incline, SquareSpheroPolygonSlidesAboveFrictionAngle) {
  double x0, y0;
  World w(test::scene(square_on_incline(30.0, true, x0, y0)));
  const double th = 30.0 * M_PI / 180;
  const double a = 1.0 * (std::sin(th) - 0.3 * std::cos(th));
  EXPECT_NEAR(acceleration_down_slope(w, 30.0), a, 0.01 * a);
}

namespace {
std::string cluster_yaml(double mu, const std::string& extra) {
  // 25 disks on a 5 x 5 grid, all moving towards the centre: many collisions, no walls.
  std::string bodies;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double x = 0.4 * (i - 2), y = 0.4 * (j - 2);
      bodies += fmt::format("  - {{x: {}, y: {}, vx: {}, vy: {}, omega: {}, diameter: {}}}\n", x, y, -x + 0.1 * j,
                            -y - 0.05 * i, 0.3 * (i - j), 0.3 + 0.01 * ((i * 7 + j * 3) % 5));
    }
  return fmt::format("kind: explicit\ndriving: {{g: 0, v0: .inf}}\ncontact: {{mu: {}}}\n{}bodies:\n{}", mu, extra,
                     bodies);
}
}  // namespace

TEST(Conservation, MomentumInAFrictionlessCluster) {
  World w(test::scene(cluster_yaml(0.0, "")));
  const Bodies& b = w.bodies();
  auto momentum = [&](double& px, double& py) {
    px = py = 0;
    for (int i = 0; i < b.size(); ++i) {
      px += b.m[i] * b.vx[i];
      py += b.m[i] * b.vy[i];
    }
  };
  double px0, py0, px, py;
  momentum(px0, py0);
  long touching = 0;
  for (int k = 0; k < 4000; ++k) {
    w.step();
    if (k % 100 == 0) touching += static_cast<long>(w.contacts_now().size());
  }
  momentum(px, py);
  EXPECT_GT(touching, 10);  // the test is not vacuous: bodies did collide
  EXPECT_NEAR(px, px0, 1e-9 * 100);
  EXPECT_NEAR(py, py0, 1e-9 * 100);
}

TEST(Conservation, EnergyNeverIncreasesInADissipativeClosedBox) {
  World w(test::scene(R"(
kind: box
driving: {g: 0, v0: .inf}
particles: {count: 120, diameter: 0.36, initial_speed: 2.0}
bunker: {width: 4.0, height: 7.0}
)"));
  double prev = w.energy().total();
  const double e0 = prev;
  for (int k = 0; k < 300; ++k) {
    run_for(w, 0.01);
    const double e = w.energy().total();
    // Verlet's energy fluctuates by O(dt^2) around the shadow energy; the tolerance is far below
    // the dissipation per sample.
    EXPECT_LE(e, prev + 1e-4 * e0) << "t = " << w.time();
    prev = e;
  }
  EXPECT_LT(prev, 0.5 * e0);  // and it did dissipate
}

TEST(Pedestrian, FreePedestrianAlignsWithoutOvershootOrRunaway) {
  // Desired direction straight down (target below, x = 0): shoulders must turn to horizontal.
  World w(test::scene(R"(
kind: explicit
model: pedestrian
driving: {g: 1.0, v0: 6.0}
pedestrian: {omega_rot: 4.0, zeta: 1.0}
bodies: [{x: 0, y: 10, theta: 1.0, diameter: 0.36, aspect_ratio: 2.0}]
)"));
  const Bodies& b = w.bodies();
  double first = wrap_half_turn(b.th[0]);
  bool sign_changed = false;
  for (int k = 0; k < 100; ++k) {
    run_for(w, 0.03);
    const double err = wrap_half_turn(b.th[0]);
    sign_changed = sign_changed || (err * first < 0 && std::abs(err) > 1e-6);
  }
  EXPECT_FALSE(sign_changed);  // critically damped: no overshoot
  EXPECT_LT(std::abs(wrap_half_turn(b.th[0])), 1e-3);
  EXPECT_LT(std::abs(b.w[0]), 1e-3);
  EXPECT_LT(b.vy[0], -1.0);  // and it walks towards the exit
}

TEST(Guards, NonFiniteStateStopsWithParticleAndStep) {
  World w(test::scene("kind: explicit\ndriving: {g: 0, v0: .inf}\nbodies: [{x: 0, y: 0}, {x: 1, y: 0}]\n"));
  w.step();
  w.bodies().vx[1] = NAN;
  try {
    w.step();
    FAIL() << "no error";
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.particle, 1);
    EXPECT_EQ(e.step, 2);
    EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos);
  }
}

TEST(Guards, ExcessiveOverlapStops) {
  World w(test::scene(R"(
kind: explicit
driving: {g: 0, v0: .inf}
measure: {max_overlap: 0.05}
bodies: [{x: 0, y: 0, vx: 20}, {x: 0.4, y: 0, vx: -20}]
)"));
  EXPECT_THROW(run_for(w, 0.05), InstabilityError);
}

// Helbing's contact terms (laws/helbing.hpp): an elastic head-on collision lasting pi / sqrt(k/m_ij),
// and the force of a sliding contact, against the law's closed forms.
TEST(HelbingLaw, HeadOnCollisionIsElasticAndLastsHalfAPeriod) {
  World w(test::scene(R"(
kind: explicit
driving: {g: 0, v0: .inf}
contact: {law: helbing, k_body: 1.2e5, kappa: 2.4e5}
particles: {mass: 80}
bodies:
  - {x: -0.31, y: 0, vx: 0.5, diameter: 0.6}
  - {x: 0.31, y: 0, vx: -0.5, diameter: 0.6}
)"));
  const Collision cf = w.contact_law().collision(40.0);
  EXPECT_EQ(cf.restitution, 1.0);
  EXPECT_NEAR(cf.t_c, M_PI / std::sqrt(1.2e5 / 40.0), 1e-12);
  EXPECT_NEAR(w.timestep().t_c, cf.t_c, 1e-12);  // the time step follows the law
  Bodies& b = w.bodies();
  double t_on = -1, t_off = -1;
  for (int k = 0; k < 100000 && t_off < 0; ++k) {
    w.step();
    const double delta = 0.6 - (b.x[1] - b.x[0]);
    if (t_on < 0 && delta > 0) t_on = w.time();
    if (t_on >= 0 && delta <= 0) t_off = w.time();
  }
  EXPECT_NEAR(t_off - t_on, cf.t_c, 2 * w.dt());
  EXPECT_NEAR(b.vx[1] - b.vx[0], 1.0, 1e-3);  // e = 1: no normal damping
}

TEST(HelbingLaw, SlidingFrictionIsKappaDeltaVt) {
  ContactParams cp;
  cp.law = "helbing";
  const auto law = make_contact_law(cp);
  const auto& h = dynamic_cast<const HelbingContact&>(*law);
  double fn = 0, ft = 0, xi = 0;
  h.force<true>(Scalar(), 0.02, -0.3, 0.7, 40.0, 0.3, 1e-3, xi, fn, ft);
  EXPECT_DOUBLE_EQ(fn, 1.2e5 * 0.02);
  EXPECT_DOUBLE_EQ(ft, -2.4e5 * 0.02 * 0.7);  // opposes the sliding, whatever mu
  EXPECT_EQ(xi, 0.0);                         // no tangential spring
  EXPECT_DOUBLE_EQ(h.energy(0.02, 0.0), 0.5 * 1.2e5 * 0.02 * 0.02);
  // A disk sliding along a wall with a fixed overlap (fixed rotation, no gravity): the law's friction
  // is a dashpot of rate c = kappa delta / m; Verlet evaluates it at the half-step velocity, so the speed
  // decays by (1 - c dt) per step (rate -c (1 + c dt / 2 + ...): 3.5 % faster at the default step),
  // after a first step of (1 - c dt / 2)^2 (it starts from the full-step velocity).
  World w(test::scene(R"(
kind: explicit
driving: {g: 0, v0: .inf}
contact: {law: helbing}
particles: {mass: 80}
walls: [{x1: -50, y1: 0, x2: 50, y2: 0}]
bodies: [{x: 0, y: 0.28, vx: 1.0, diameter: 0.6, fixed_rotation: true}]
)"));
  // Hold the overlap (0.02 m) by cancelling the normal motion each step; measure the deceleration.
  Bodies& b = w.bodies();
  const double v0 = b.vx[0];
  const double T = 0.01;
  const long n = std::lround(T / w.dt());
  for (long k = 0; k < n; ++k) {
    w.step();
    b.y[0] = 0.28;
    b.vy[0] = 0;
  }
  const double rate = std::log(b.vx[0] / v0) / (n * w.dt());
  const double c = 2.4e5 * 0.02 / 80.0;
  const double step = w.dt();
  EXPECT_NEAR(rate, (2 * std::log(1 - 0.5 * c * step) + (n - 1) * std::log(1 - c * step)) / (n * step), 0.002 * c);
}

// The Hertz-Mindlin law (laws/hertz_mindlin.hpp). Two disks (d = 0.36 m, m_ij = 50.9 kg) meet head on
// at relative speed v, no gravity: the largest overlap, the duration and the restitution of the
// simulated contact against Hertz's closed forms (undamped: delta* = (5 m_ij v^2 / (4 k_n))^(2/5),
// t_c = 2 I delta* / v with I = (2/5) B(2/5, 1/2), e = 1) at two speeds, so that t_c ~ v^(-1/5) is
// seen; with the default damping, against the law's own head-on solution (collision()), which gives
// the time step and the restitution reported; and the force, with its Coulomb cut.
namespace {
struct HertzMeasured {
  double delta_max, t_c, e;
  double energy_drift;  // largest |E_kin + E_elastic - E_0| / E_0 during the contact
};
HertzMeasured hertz_head_on(double v, double gamma_n, double v_ref) {
  World w(test::scene(fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
contact: {{law: hertz_mindlin, hertz_gamma_n: {}, hertz_v_ref: {}, mu: 0}}
bodies:
  - {{x: -0.1805, y: 0, vx: {}, diameter: 0.36}}
  - {{x: 0.1805, y: 0, vx: {}, diameter: 0.36}}
)",
                                  gamma_n, v_ref, 0.5 * v, -0.5 * v)));
  Bodies& b = w.bodies();
  const double d = 0.36, e0 = w.energy().total();
  double t_on = -1, t_off = -1, prev = d - (b.x[1] - b.x[0]);
  HertzMeasured m{0, 0, 0, 0};
  for (int k = 0; k < 200000 && t_off < 0; ++k) {
    w.step();
    const double delta = d - (b.x[1] - b.x[0]), t = w.time();
    if (prev <= 0 && delta > 0) t_on = t - w.dt() * delta / (delta - prev);
    if (t_on >= 0 && prev > 0 && delta <= 0) t_off = t - w.dt() * delta / (delta - prev);
    if (delta > 0) m.energy_drift = std::max(m.energy_drift, std::abs(w.energy().total() - e0) / e0);
    m.delta_max = std::max(m.delta_max, delta);
    prev = delta;
  }
  run_for(w, 0.01);
  m.t_c = t_off - t_on;
  m.e = (b.vx[1] - b.vx[0]) / v;
  return m;
}
}  // namespace

TEST(HertzMindlin, UndampedHeadOnCollisionsMatchHertzsClosedForms) {
  const double m_ij = 0.5 * 1000 * M_PI * 0.18 * 0.18, k_n = 3.0e7;
  const double I = 0.4 * std::beta(0.4, 0.5);  // int_0^1 (1 - x^(5/2))^(-1/2) dx
  double t_c[2];
  for (int s = 0; s < 2; ++s) {
    const double v = s == 0 ? 1.0 : 4.0;
    const double delta_star = std::pow(5 * m_ij * v * v / (4 * k_n), 0.4);
    const HertzMeasured got = hertz_head_on(v, 0.0, 1.0);
    EXPECT_NEAR(got.delta_max, delta_star, 1e-3 * delta_star) << "v " << v;
    EXPECT_NEAR(got.t_c, 2 * I * delta_star / v, 2e-3 * got.t_c) << "v " << v;
    EXPECT_NEAR(got.e, 1.0, 1e-4) << "v " << v;
    EXPECT_LT(got.energy_drift, 2e-3) << "v " << v << ": E_kin + (2/5) k_n delta^(5/2) is conserved";
    t_c[s] = got.t_c;
  }
  EXPECT_NEAR(t_c[1] / t_c[0], std::pow(4.0, -0.2), 0.01);  // a Hertz contact is shorter when faster
  // The law's closed forms, which the time step reads: the contact at hertz_v_ref (1 m/s).
  ContactParams cp;
  cp.law = "hertz_mindlin";
  cp.coefficients["hertz_gamma_n"] = 0.0;
  const auto law = make_contact_law(cp);
  const Collision cf = law->collision(m_ij);
  EXPECT_NEAR(cf.t_c, 2 * I * std::pow(5 * m_ij / (4 * k_n), 0.4), 1e-12);
  EXPECT_EQ(cf.restitution, 1.0);
  EXPECT_NEAR(law->contact_time(law->omega_normal(1 / m_ij)), cf.t_c, 1e-12);
}

TEST(HertzMindlin, DampedHeadOnCollisionsMatchTheLawsOwnSolution) {
  const double m_ij = 0.5 * 1000 * M_PI * 0.18 * 0.18;
  double e[2];
  for (int s = 0; s < 2; ++s) {
    const double v = s == 0 ? 1.0 : 4.0;
    ContactParams cp;
    cp.law = "hertz_mindlin";
    cp.coefficients["hertz_v_ref"] = v;
    const Collision cf = make_contact_law(cp)->collision(m_ij);
    const HertzMeasured got = hertz_head_on(v, 1.25e3, v);
    EXPECT_NEAR(got.e, cf.restitution, 0.005 * cf.restitution) << "v " << v;
    EXPECT_NEAR(got.t_c, cf.t_c, 0.01 * cf.t_c) << "v " << v;
    EXPECT_LT(cf.restitution, 0.7) << "v " << v;
    e[s] = got.e;
  }
  EXPECT_LT(e[1], e[0]);  // the dashpot's share grows with the speed
}

TEST(HertzMindlin, ForceIsHertzianAndTheSpringSlidesAtTheCoulombLimit) {
  ContactParams cp;
  cp.law = "hertz_mindlin";
  const auto law = make_contact_law(cp);
  const auto& h = dynamic_cast<const HertzMindlin&>(*law);
  const double delta = 0.004, root = std::sqrt(delta);
  double fn = 0, ft = 0, xi = 0;
  h.force<true>(Scalar(), delta, -0.2, 0.01, 50.0, 0.3, 1e-3, xi, fn, ft);  // sticking
  EXPECT_NEAR(fn, root * (3.0e7 * delta + 50.0 * 1.25e3 * 0.2), 1e-9 * fn);
  EXPECT_DOUBLE_EQ(xi, 0.01 * 1e-3);
  EXPECT_NEAR(ft, -3.0e6 * root * xi, 1e-12 * std::abs(ft));
  xi = 1.0;  // far past the limit: cut back to it
  h.force<true>(Scalar(), delta, 0.0, 0.0, 50.0, 0.3, 1e-3, xi, fn, ft);
  EXPECT_NEAR(fn, 3.0e7 * delta * root, 1e-9 * fn);
  EXPECT_NEAR(ft, -0.3 * fn, 1e-12 * fn);
  EXPECT_NEAR(xi, 0.3 * fn / (3.0e6 * root), 1e-15);
  EXPECT_DOUBLE_EQ(h.energy(delta, 0.0), 0.4 * 3.0e7 * std::pow(delta, 2.5));
}

// The random force: the velocity variance of a free particle with drag gamma matches the closed form
// <v^2> = sigma^2 t_sigma / (m^2 gamma (2 - gamma dt)) per component (the step's own closed form; the
// continuum value sigma^2 t_sigma / (2 gamma m^2) as dt -> 0), for two time steps 4x apart: its effect
// does not depend on dt. Same seed, same run.
TEST(Noise, FreeParticleVelocityVarianceMatchesTheClosedForm) {
  for (double dt : {0.005, 0.02}) {
    World w(test::scene(fmt::format(R"(
kind: explicit
driving: {{g: 1.0, v0: 1.0, noise: 2.0, noise_time: 0.5}}
contact: {{k_n: 1000, k_t: 100}}
particles: {{mass: 1.0}}
integration: {{dt: {}}}
bodies: [{{x: 0, y: 0}}]
)",
                                    dt)));
    const Bodies& b = w.bodies();
    const double gamma = 1.0, m = 1.0, expected = 2.0 * 2.0 * 0.5 / (m * m * gamma * (2 - gamma * dt));
    run_for(w, 10.0);  // forget the start (10 relaxation times)
    double sum2 = 0, sumy = 0, sumy2 = 0;
    long count = 0;
    const long every = std::lround(0.1 / dt), n = std::lround(4000.0 / dt);
    for (long k = 0; k < n; ++k) {
      w.step();
      if (k % every) continue;
      sum2 += b.vx[0] * b.vx[0];
      sumy += b.vy[0];
      sumy2 += b.vy[0] * b.vy[0];
      ++count;
    }
    const double var_x = sum2 / count, var_y = sumy2 / count - (sumy / count) * (sumy / count);
    // 4000 relaxation times: the variance is known to about 3 %.
    EXPECT_NEAR(var_x, expected, 0.08 * expected) << "dt " << dt;
    EXPECT_NEAR(var_y, expected, 0.08 * expected) << "dt " << dt;
    EXPECT_NEAR(sumy / count, -1.0, 0.1);  // the drift v0 is unchanged
  }
  const std::string yaml = "kind: explicit\ndriving: {noise: 5.0}\nbodies: [{x: 0, y: 0}]\n";
  World a(test::scene(yaml)), b(test::scene(yaml)), c(test::scene(yaml + "seed: 2\n"));
  run_for(a, 0.05);
  run_for(b, 0.05);
  run_for(c, 0.05);
  EXPECT_EQ(a.bodies().vx[0], b.bodies().vx[0]);
  EXPECT_NE(a.bodies().vx[0], c.bodies().vx[0]);
}

// The Box2D twin of exitflow::World. See box2d_world.hpp for how each piece of physics is matched.
#include "crosscheck/box2d_world.hpp"

#include <box2d/box2d.h>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "exitflow/contact_law.hpp"
#include "exitflow/contacts.hpp"
#include "exitflow/scene.hpp"

namespace crosscheck {
namespace {

// Fixture user data: 2 i + 2 for particle i, 2 k + 3 for wall k (0 = not ours).
uintptr_t tag_particle(int i) { return 2 * static_cast<uintptr_t>(i) + 2; }
uintptr_t tag_wall(int k) { return 2 * static_cast<uintptr_t>(k) + 3; }
bool is_wall(uintptr_t tag) { return tag & 1; }
int index_of(uintptr_t tag) { return static_cast<int>((tag - 2) / 2); }

uintptr_t tag_of(b2Fixture* f) { return f->GetUserData().pointer; }

double gamma_of(const exitflow::DrivingParams& d) { return std::isinf(d.v0) ? 0.0 : d.g / d.v0; }

}  // namespace

double restitution_for(const exitflow::ContactLaw& law, double m_ij) { return law.collision(m_ij).restitution; }

// Every new contact gets the restitution of its pair, the friction of its kind and the threshold.
class Box2DWorld::Listener : public b2ContactListener {
 public:
  Listener(const exitflow::Params& p, double threshold)
      : law_(exitflow::make_contact_law(p.contact)), mu_(p.contact.mu), mu_wall_(p.contact.mu_wall < 0 ? p.contact.mu : p.contact.mu_wall),
        threshold_(threshold) {}
  void BeginContact(b2Contact* contact) override {
    b2Fixture* fa = contact->GetFixtureA();
    b2Fixture* fb = contact->GetFixtureB();
    const bool wall = is_wall(tag_of(fa)) || is_wall(tag_of(fb));
    const float ma = fa->GetBody()->GetMass(), mb = fb->GetBody()->GetMass();
    // A static body has mass 0 in Box2D: against a wall m_ij is the particle's mass.
    const double m_ij = wall ? (ma > 0 ? ma : mb) : double(ma) * mb / (double(ma) + mb);
    contact->SetRestitution(static_cast<float>(restitution_for(*law_, m_ij)));
    contact->SetFriction(static_cast<float>(wall ? mu_wall_ : mu_));
    contact->SetRestitutionThreshold(static_cast<float>(threshold_));
  }

 private:
  std::unique_ptr<exitflow::ContactLaw> law_;  // the scene's contact law: its restitution closed form
  double mu_, mu_wall_, threshold_;
};

Box2DWorld::Box2DWorld(const exitflow::Params& p, const Box2DOptions& opt)
    : p_(p), opt_(opt), rng_(p.seed), scene_(exitflow::build_scene(p_, rng_)) {
  if (p.model != "granular")
    throw exitflow::SceneError(p.source, "model", p.model, "must be granular for the Box2D cross-check");
  exitflow::Bodies& b = scene_.bodies;
  for (int i = 0; i < b.size(); ++i)
    if (b.h[i] != 0)
      throw exitflow::SceneError(p.source, "particles.aspect_ratio", 1.0 + b.h[i] / b.r[i],
                                 "must be 1 (disks) for the Box2D cross-check");
  if (!p.obstacles.empty())  // their walls have radii and lie after the scene's own, which the walls below assume last
    throw exitflow::SceneError(p.source, "obstacles", fmt::format("{} obstacles", p.obstacles.size()),
                               "must be [] for the Box2D cross-check");
  if (!(opt.dt > 0)) throw std::invalid_argument("Box2D time step must be > 0");

  threshold_ = opt.restitution_threshold >= 0 ? opt.restitution_threshold
                                              : std::max(1e-3, opt.threshold_gdt * p.driving.g * opt.dt);
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, static_cast<float>(-p.driving.g)));
  world_->SetAllowSleeping(false);
  listener_ = std::make_unique<Listener>(p_, threshold_);
  world_->SetContactListener(listener_.get());

  const float mu = static_cast<float>(p.contact.mu);
  const float mu_wall = static_cast<float>(p.contact.mu_wall < 0 ? p.contact.mu : p.contact.mu_wall);

  // Particles.
  double m_min = 1e300;
  for (int i = 0; i < b.size(); ++i) m_min = std::min(m_min, b.m[i]);
  const auto law = exitflow::make_contact_law(p.contact);
  e_pair_ = b.size() > 0 ? restitution_for(*law, 0.5 * m_min) : 0.0;
  e_wall_ = b.size() > 0 ? restitution_for(*law, m_min) : 0.0;
  const float damping = static_cast<float>(gamma_of(p.driving));
  for (int i = 0; i < b.size(); ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(b.x[i]), static_cast<float>(b.y[i]));
    def.angle = static_cast<float>(b.th[i]);
    def.linearVelocity.Set(static_cast<float>(b.vx[i]), static_cast<float>(b.vy[i]));
    def.angularVelocity = static_cast<float>(b.w[i]);
    def.linearDamping = damping;
    def.angularDamping = 0.0f;  // our engine has no rotational drag
    def.fixedRotation = b.inv_I[i] == 0;
    def.allowSleep = false;
    b2Body* body = world_->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(b.r[i]);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = static_cast<float>(p.particles.density);  // kg/m^2: m = rho pi r^2 as ours
    fd.friction = mu;
    fd.restitution = static_cast<float>(e_pair_);
    fd.restitutionThreshold = static_cast<float>(threshold_);
    fd.userData.pointer = tag_particle(i);
    body->CreateFixture(&fd);
    body_.push_back(body);
  }

  // Walls: one static body each (the lid can then be switched off alone).
  const int n_walls = static_cast<int>(scene_.walls.size());
  const int n_extra = static_cast<int>(p.walls.size());  // build_scene appends the scene's walls last
  const float skin = b2_polygonRadius;
  for (int k = 0; k < n_walls; ++k) {
    const exitflow::Wall& w = scene_.walls[k];
    double ax = w.a.x, ay = w.a.y, bx = w.b.x, by = w.b.y;
    if (opt.shift_walls) {
      // The side of the bodies: the container's interior, or the nearest initial body.
      double rx = 0, ry = 0.5 * p.bunker.height;
      if (k >= n_walls - n_extra && b.size() > 0) {
        double best = 1e300;
        for (int i = 0; i < b.size(); ++i) {
          const exitflow::Closest c = exitflow::closest_point_segment({b.x[i], b.y[i]}, w.a, w.b);
          if (c.distance < best) best = c.distance, rx = b.x[i], ry = b.y[i];
        }
      }
      const double ux = bx - ax, uy = by - ay, len = std::hypot(ux, uy);
      double nx = -uy / len, ny = ux / len;
      if ((rx - ax) * nx + (ry - ay) * ny < 0) nx = -nx, ny = -ny;
      const double s = skin - w.r;
      ax -= s * nx, ay -= s * ny, bx -= s * nx, by -= s * ny;
      // Floor ends at the exit: move the rounded end outwards so its inner edge is at x = +-D/2.
      if (scene_.has_exit && k != scene_.lid && k < n_walls - n_extra) {
        const double he = scene_.half_exit;
        auto end_at_exit = [&](double ex, double ey) { return std::abs(std::abs(ex) - he) < 1e-12 && std::abs(ey) < 1e-12; };
        if (end_at_exit(w.a.x, w.a.y)) {
          const double target = std::copysign(he + skin, w.a.x), lam = (target - ax) / (ux / len);
          ax += lam * ux / len, ay += lam * uy / len;
        }
        if (end_at_exit(w.b.x, w.b.y)) {
          const double target = std::copysign(he + skin, w.b.x), lam = (target - bx) / (-ux / len);
          bx -= lam * ux / len, by -= lam * uy / len;
        }
      }
    }
    wall_geom_.push_back({ax, ay, bx, by});
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* body = world_->CreateBody(&def);
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(static_cast<float>(ax), static_cast<float>(ay)),
                     b2Vec2(static_cast<float>(bx), static_cast<float>(by)));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.friction = mu_wall;
    fd.restitution = static_cast<float>(e_wall_);
    fd.restitutionThreshold = static_cast<float>(threshold_);
    fd.userData.pointer = tag_wall(k);
    body->CreateFixture(&fd);
    body->SetEnabled(w.enabled);
    wall_.push_back(body);
  }
  lid_closed_ = scene_.lid >= 0;
}

Box2DWorld::~Box2DWorld() = default;

void Box2DWorld::bookkeeping() {
  if (lid_closed_ && t_ >= p_.bunker.settle_time) {
    wall_[scene_.lid]->SetEnabled(false);
    scene_.walls[scene_.lid].enabled = false;
    lid_closed_ = false;
  }
  exitflow::Bodies& b = scene_.bodies;
  for (auto it = parked_.begin(); it != parked_.end();) {
    const int i = *it;
    if (exitflow::reinject(p_, scene_, b, i, rng_)) {
      b2Body* body = body_[i];
      body->SetTransform(b2Vec2(static_cast<float>(b.x[i]), static_cast<float>(b.y[i])), static_cast<float>(b.th[i]));
      body->SetLinearVelocity(b2Vec2(0, 0));
      body->SetAngularVelocity(0);
      body->SetEnabled(true);
      it = parked_.erase(it);
    } else {
      ++it;
    }
  }
}

void Box2DWorld::step() {
  bookkeeping();
  world_->Step(static_cast<float>(opt_.dt), opt_.velocity_iterations, opt_.position_iterations);
  ++steps_;
  t_ = steps_ * opt_.dt;
  sync_and_measure();
}

void Box2DWorld::sync_and_measure() {
  exitflow::Bodies& b = scene_.bodies;
  const double remove_depth = p_.bunker.remove_depth;
  for (int i = 0; i < b.size(); ++i) {
    if (!b.active[i]) continue;
    const b2Body* body = body_[i];
    const b2Vec2 x = body->GetPosition(), v = body->GetLinearVelocity();
    b.x[i] = x.x, b.y[i] = x.y, b.th[i] = body->GetAngle();
    b.vx[i] = v.x, b.vy[i] = v.y, b.w[i] = body->GetAngularVelocity();
    if (!std::isfinite(b.x[i] + b.y[i] + b.vx[i] + b.vy[i]))
      throw exitflow::InstabilityError(
          "Box2D: particle " + std::to_string(i) + " has a non-finite state at t = " + std::to_string(t_) + " s", i,
          steps_, t_);
    if (scene_.has_exit && exitflow::count_exit(b, i, t_, remove_depth, p_.bunker.reinject, exits_, parked_))
      body_[i]->SetEnabled(false);  // outside Step: allowed
  }
}

void Box2DWorld::describe(nlohmann::json& j) const {
  j["engine"] = "box2d";
  j["t_c"] = nullptr;  // rigid contacts: no contact duration
  j["restitution"] = e_pair_;
  j["restitution_wall"] = e_wall_;
  j["box2d"] = {{"version", std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
                                std::to_string(b2_version.revision)},
                {"velocity_iterations", opt_.velocity_iterations},
                {"position_iterations", opt_.position_iterations},
                {"restitution_threshold", threshold_},
                {"skin", b2_polygonRadius},
                {"walls_shifted", opt_.shift_walls}};
}

WallForce Box2DWorld::wall_force(int k) const {
  WallForce f;
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const uintptr_t ta = tag_of(c->GetFixtureA()), tb = tag_of(c->GetFixtureB());
    const bool wall_a = is_wall(ta) && index_of(ta) == k, wall_b = is_wall(tb) && index_of(tb) == k;
    if (!wall_a && !wall_b) continue;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    const b2Manifold* m = c->GetManifold();
    const b2Vec2 n = wm.normal, t = b2Cross(n, 1.0f);  // the solver's tangent
    double px = 0, py = 0;
    for (int q = 0; q < m->pointCount; ++q) {
      px += m->points[q].normalImpulse * n.x + m->points[q].tangentImpulse * t.x;
      py += m->points[q].normalImpulse * n.y + m->points[q].tangentImpulse * t.y;
    }
    // The solver adds P to B and takes it from A.
    const double sign = wall_b ? 1.0 : -1.0;
    f.fx += sign * px / opt_.dt;
    f.fy += sign * py / opt_.dt;
    ++f.contacts;
  }
  return f;
}

void Box2DWorld::box2d_wall(int k, double& x1, double& y1, double& x2, double& y2) const {
  const auto& g = wall_geom_.at(k);
  x1 = g[0], y1 = g[1], x2 = g[2], y2 = g[3];
}

}  // namespace crosscheck

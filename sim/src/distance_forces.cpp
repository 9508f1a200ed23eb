// Stage 3, forces at a distance. See distance_forces.hpp; the kinds are below.
#include "exitflow/distance_forces.hpp"

#include <algorithm>
#include <cmath>

#include "exitflow/contacts_simd.hpp"
#include "exitflow/registries.hpp"

namespace exitflow {
namespace {

// Social repulsion (params.hpp, SocialParams): A exp(-s/B) along n, weighted by the anisotropy
// lambda + (1 - lambda)(1 + cos phi)/2 with cos phi = e_i . (-n).
class SocialRepulsion final : public DistanceForce {
 public:
  explicit SocialRepulsion(const SocialParams& p) : p_(p) {}
  double range() const override { return p_.range; }
  bool walls() const override { return p_.walls; }
  bool symmetric() const override { return p_.anisotropy == 1.0; }
  bool needs_direction() const override { return p_.anisotropy != 1.0; }
  Vec2 on_i(const Gap& g, const Bodies&, const std::vector<Vec2>& desired) const override {
    double f = p_.A * std::exp(-g.s / p_.B);
    if (p_.anisotropy != 1.0) {
      const double cos_phi = -dot(desired[g.i], g.n);
      f *= p_.anisotropy + (1 - p_.anisotropy) * 0.5 * (1 + cos_phi);
    }
    return f * g.n;
  }

 private:
  SocialParams p_;
};

// Torque of force F applied at point c on body i (none for a disk: F passes through its centre).
inline void apply(Bodies& b, int i, Vec2 c, Vec2 F) {
  b.fx[i] += F.x;
  b.fy[i] += F.y;
  if (b.h[i] > 0) b.tq[i] += cross(c - Vec2{b.x[i], b.y[i]}, F);
}

}  // namespace

const Registry<DistanceForceKind>& distance_forces() {
  static const Registry<DistanceForceKind> r{
      {"social",
       {[](const Params& p) -> std::unique_ptr<DistanceForce> { return std::make_unique<SocialRepulsion>(p.social); }},
       "social repulsion A exp(-s/B), Helbing, Farkas & Vicsek (2000); keys social.*"},
  };
  return r;
}
const Names& distance_force_names() { return distance_forces(); }

DistanceForces::DistanceForces(const Params& p, const Bodies& b) : simd_(p.contact.simd) {
  for (const std::string& name : p.forces) {
    kinds_.push_back(distance_forces().at(name, "force at a distance").make(p));
    range_ = std::max(range_, kinds_.back()->range());
    walls_ = walls_ || kinds_.back()->walls();
    direction_ = direction_ || kinds_.back()->needs_direction();
    info_.push_back({kinds_.back()->range(), kinds_.back()->walls(), kinds_.back()->symmetric()});
  }
  for (int i = 0; i < b.size(); ++i) {
    stride_ = std::max(stride_, b.vertex_count(i));
    shapes_ = shapes_ || b.h[i] > 0;
  }
}

double DistanceForces::range_of(const Params& p) {
  double r = 0;
  for (const std::string& name : p.forces) r = std::max(r, distance_forces().at(name, "force at a distance").make(p)->range());
  return r;
}

// Entry k: whether the pair can be within range (the walls, the bounding circles, and for a stadium i
// pass 1's tighter test), and for the pairs that need no segment test (walls, two disks) their
// closest points. Returns 0: out of range; 1: `cl` set; 2: two stadia, the segment test to do; 3: a
// stadium against wall -1 - j, the segment test to do (segment_test below).
// Forced inline (as apply_pair): called once per entry, as calls they cost disk scenes 25 % of a step.
[[gnu::always_inline]] inline int DistanceForces::screen(const Bodies& b, const std::vector<Wall>& walls, const PairList& list, int k,
                           Closest& cl) const {
  const int i = list.i[k], j = list.j[k];
  if (j < 0) {
    const Wall& w = walls[-1 - j];
    if (!walls_ || !w.enabled) return 0;
    if (b.h[i] == 0) {
      cl = closest_point_segment({b.x[i], b.y[i]}, w.a, w.b);
    } else if (b.vertex_count(i) == 2) {
      return 3;
    } else {
      const Vec2 ends[2] = {w.a, w.b};
      cl = closest_skeletons(&vertices_[stride_ * i], b.vertex_count(i), ends, 2);
    }
    return 1;
  }
  // Bounding circles farther apart than the range: nothing to do (most entries of a large range).
  const double dx = b.x[j] - b.x[i], dy = b.y[j] - b.y[i];
  const double reach = b.h[i] + b.r[i] + b.h[j] + b.r[j] + range_;
  const double d2 = dx * dx + dy * dy;
  if (d2 >= reach * reach) return 0;
  if (b.h[i] == 0 && b.h[j] == 0) {  // two disks: the centres are the skeletons
    const double d = std::sqrt(d2);
    if (d - b.r[i] - b.r[j] >= range_) return 0;
    cl.pa = {b.x[i], b.y[i]};
    cl.pb = {b.x[j], b.y[j]};
    cl.distance = d;
    cl.normal = d > 0 ? Vec2{-dx / d, -dy / d} : Vec2{0, 1};
    return 1;
  }
  const Vec2* vi = &vertices_[stride_ * i];
  if (b.vertex_count(i) == 2) {
    // Tighter than the circles for a stadium i (pass 1 of the contacts does the same): every point of
    // j's skeleton lies within h_j of its centre, so the skeletons are at least
    // dist(skeleton of i, centre of j) - h_j apart. Beyond the range by more than 1e-9 m (far above
    // rounding), the pair's gap would be found >= range: skipped, the same result.
    const Vec2 e = vi[1] - vi[0], u = Vec2{b.x[j], b.y[j]} - vi[0];
    const double ee = dot(e, e);
    const double t = ee > 0 ? std::clamp(dot(u, e) / ee, 0.0, 1.0) : 0.0;
    const Vec2 w = u - t * e;
    const double lim = range_ + b.r[i] + b.r[j] + b.h[j] + 1e-9;
    if (dot(w, w) >= lim * lim) return 0;
    if (b.vertex_count(j) == 2) return 2;
  }
  cl = closest_skeletons(vi, b.vertex_count(i), &vertices_[stride_ * j], b.vertex_count(j));
  return 1;
}

// The segment test of an entry of kind 2 (two stadia) or 3 (a stadium and a wall), in scalar code.
// A body's vertices start at stride_ x its index (stride_ = 2 on the vector path, larger where a polygon
// is in the scene and the scalar loop runs).
inline Closest DistanceForces::segment_test(const std::vector<Wall>& walls, const PairList& list, int k) const {
  const int i = list.i[k], j = list.j[k];
  if (j >= 0) return closest_skeletons(&vertices_[stride_ * i], 2, &vertices_[stride_ * j], 2);
  const Vec2 ends[2] = {walls[-1 - j].a, walls[-1 - j].b};
  return closest_skeletons(&vertices_[stride_ * i], 2, ends, 2);
}

double DistanceForces::wall_distance(const Bodies& b, int i, const Wall& w) const {
  if (b.h[i] == 0) return closest_point_segment({b.x[i], b.y[i]}, w.a, w.b).distance;
  const Vec2 ends[2] = {w.a, w.b};
  return closest_skeletons(&vertices_[stride_ * i], b.vertex_count(i), ends, 2).distance;
}

// Entry k with its closest points: the forces of every kind within range, added to i and j. An edge of
// a polygon obstacle acts only where it is the polygon's closest edge (bodies.hpp, edge_owns): the
// polygon repels once, as a wall.
[[gnu::always_inline]] inline void DistanceForces::apply_pair(Bodies& b, const PairList& list, int k, const Closest& cl, const std::vector<Wall>& walls) {
  const int i = list.i[k], j = list.j[k];
  const bool wall = j < 0;
  const double rj = wall ? walls[-1 - j].r : b.r[j];
  const Gap g{i, j, cl.distance - b.r[i] - rj, cl.normal};
  if (g.s >= range_) return;
  if (wall) {
    const Wall& w = walls[-1 - j];
    if (w.next >= 0 &&
        !edge_owns(cl.distance, wall_distance(b, i, walls[w.prev]), wall_distance(b, i, walls[w.next])))
      return;
  }
  Vec2 Fi{0, 0}, Fj{0, 0};
  for (size_t q = 0; q < kinds_.size(); ++q) {
    const Kind& f = info_[q];
    if (g.s >= f.range || (wall && !f.walls)) continue;
    const Vec2 fi = kinds_[q]->on_i(g, b, desired_);
    Fi = Fi + fi;
    if (wall) continue;
    Fj = Fj + (f.symmetric ? -1.0 * fi : kinds_[q]->on_i(Gap{j, i, g.s, -1.0 * g.n}, b, desired_));
  }
  apply(b, i, cl.pa - b.r[i] * g.n, Fi);
  if (!wall) apply(b, j, cl.pb + rj * g.n, Fj);
}

void DistanceForces::compute(Bodies& b, const std::vector<Wall>& walls, const PairList& list, const Drive& drive,
                             const Model& model) {
  const int n = b.size();
  if (shapes_) {  // some body is not a disk
    vertices_.resize(static_cast<size_t>(stride_) * n);
    for (int i = 0; i < n; ++i) skeleton_vertices(b.shape(i), b.x[i], b.y[i], b.th[i], &vertices_[stride_ * i]);
  }
  if (direction_) {
    desired_.resize(n);
    for (int i = 0; i < n; ++i) desired_[i] = b.active[i] ? model.direction(drive, b, i) : Vec2{0, -1};
  }
  const int entries = list.start[n];
  if (!simd_ || !shapes_ || stride_ != 2) {  // the scalar loop
    for (int k = 0; k < entries; ++k) {
      Closest cl;
      const int kind = screen(b, walls, list, k, cl);
      if (kind == 0) continue;
      if (kind >= 2) cl = segment_test(walls, list, k);
      apply_pair(b, list, k, cl, walls);
    }
    return;
  }
  // Stadia (and disks): by blocks of entries, the closest points of the stadium pairs and of the
  // stadia against walls from the vector kernels (contacts_simd.hpp), then every pair's forces in list
  // order, as the scalar loop adds them. The walls' ends follow the bodies' vertices, wall w as body
  // n + w; the kernels' pairs (bodies seg_i, seg_j) are in lane order, each lane its own entry.
  constexpr int kBlock = 256, kScreened = 4 * kBlock;
  static_assert(kBlock <= simd::kLanes);
  vertices_.resize(2 * (static_cast<size_t>(n) + walls.size()));
  for (size_t w = 0; w < walls.size(); ++w) {
    vertices_[2 * (n + w)] = walls[w].a;
    vertices_[2 * (n + w) + 1] = walls[w].b;
  }
  alignas(64) double out[simd::kSegmentOutputs * kBlock];
  int seg_i[kBlock], seg_j[kBlock], sk[kScreened];
  unsigned char kind[kScreened];
  screened_cl_.resize(kScreened);
  for (int k0 = 0; k0 < entries;) {
    // The next entries, up to kBlock segment tests and kScreened entries within reach among them.
    int ns = 0, m = 0, k1 = k0;
    for (; k1 < entries && ns < kBlock && m < kScreened; ++k1) {
      kind[m] = static_cast<unsigned char>(screen(b, walls, list, k1, screened_cl_[m]));
      if (kind[m] == 0) continue;
      if (kind[m] >= 2) {
        const int j = list.j[k1];
        seg_i[ns] = list.i[k1];
        seg_j[ns++] = j >= 0 ? j : n - 1 - j;
      }
      sk[m++] = k1;
    }
    simd::segment_pairs(&vertices_[0].x, seg_i, seg_j, simd::lanes(), ns, out, kBlock);
    int s = 0;
    for (int q = 0; q < m; ++q) {
      const int k = sk[q];
      if (kind[q] == 1) {
        apply_pair(b, list, k, screened_cl_[q], walls);
        continue;
      }
      Closest c;
      if (!simd::lane_closest(out + s++, kBlock, c)) c = segment_test(walls, list, k);
      apply_pair(b, list, k, c, walls);
    }
    k0 = k1;
  }
}

}  // namespace exitflow

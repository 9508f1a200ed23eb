// Stage 2, contacts (contacts.hpp): the narrow phase the scene needs, its law and its path, chosen
// once; each step then runs the loops of that path: contacts_scalar.cpp, contacts_vector.cpp (disks and
// stadia) or contacts_polygons.cpp, on one thread or several (contacts_threads.cpp).
#include "exitflow/contacts.hpp"

#include "contacts_entry.hpp"
#include "exitflow/contacts_simd.hpp"
#include "exitflow/trig.hpp"

namespace exitflow {

void compute_shapes(const Bodies& b, const std::vector<Wall>& walls, Contacts::Scratch& sc, int mode, int stride) {
  const int n = b.size();
  if (mode == kPolygons) {
    sc.vertices.resize(static_cast<size_t>(stride) * n);
    sc.circles.resize(3 * static_cast<size_t>(stride) * n);
    sc.edge_ends.resize(4 * (static_cast<size_t>(stride) * n + walls.size()));
    // The walls: their ends (as narrow_phase passes them to closest_skeletons), their circles, and
    // their edges after the bodies' in edge_ends (wall w at stride n + w).
    sc.wall_ends.resize(2 * walls.size());
    sc.wall_circles.resize(3 * walls.size());
    for (size_t w = 0; w < walls.size(); ++w) {
      sc.wall_ends[2 * w] = walls[w].a;
      sc.wall_ends[2 * w + 1] = walls[w].b;
      double* c = &sc.wall_circles[3 * w];
      edge_circles(&sc.wall_ends[2 * w], 2, c, c + 1, c + 2);
      double* o = &sc.edge_ends[4 * (static_cast<size_t>(stride) * n + w)];
      o[0] = walls[w].a.x, o[1] = walls[w].a.y, o[2] = walls[w].b.x, o[3] = walls[w].b.y;
    }
    for (int i = 0; i < n; ++i) {
      const Vec2* v = &sc.vertices[stride * i];
      skeleton_vertices(b.shape(i), b.x[i], b.y[i], b.th[i], &sc.vertices[stride * i]);
      const int nv = b.vertex_count(i);
      double* c = &sc.circles[3 * stride * i];
      edge_circles(v, nv, c, c + stride, c + 2 * stride);
      for (int e = 0; e < skeleton_edges(nv); ++e) {
        Vec2 p0, p1;
        skeleton_edge(v, nv, e, p0, p1);
        double* o = &sc.edge_ends[4 * (stride * i + e)];
        o[0] = p0.x, o[1] = p0.y, o[2] = p1.x, o[3] = p1.y;
      }
    }
  } else if (mode == kDisks) {
    sc.wall_data.assign(simd::kWallFields * walls.size(), 0.0);
    for (size_t w = 0; w < walls.size(); ++w) {
      const Vec2 d = walls[w].b - walls[w].a;  // as closest_point_segment computes d and |d|^2
      double* o = &sc.wall_data[simd::kWallFields * w];
      o[0] = walls[w].a.x, o[1] = walls[w].a.y, o[2] = d.x, o[3] = d.y, o[4] = dot(d, d), o[5] = walls[w].r;
    }
  } else if (mode == kSegments) {
    sc.axis.resize(n);
    sc.sin_th.resize(n);
    sc.cos_th.resize(n);
    sin_cos(n, b.th.data(), sc.sin_th.data(), sc.cos_th.data());
    for (int i = 0; i < n; ++i) sc.axis[i] = {b.h[i] * sc.cos_th[i], b.h[i] * sc.sin_th[i]};
  }
}

Contacts::Contacts(const ContactParams& p, double max_overlap, const Bodies& b, const std::vector<Wall>& walls)
    : law_(make_contact_law(p)), setup_{law_.get(), p.mu, p.mu_wall < 0 ? p.mu : p.mu_wall, max_overlap, 2, p.simd} {
  double mu_walls = setup_.mu_wall;  // the largest friction of a wall, obstacles' own included
  for (const Wall& w : walls) mu_walls = std::max(mu_walls, w.mu);
  friction_ = law_->tangential_spring() && (setup_.mu > 0 || mu_walls > 0);
  threads_ = std::max(1, p.threads);
  share_.resize(threads_ + 1);  // equal shares until the threads' times are measured (rebalance)
  for (int t = 0; t <= threads_; ++t) share_[t] = static_cast<double>(t) / threads_;
  busy_.assign(threads_, 0.0);
  // The narrow phase the scene needs: centre distances for disks only, segment tests for disks and
  // stadia, vertex lists once a polygon is present.
  mode_ = kDisks;
  for (int i = 0; i < b.size(); ++i) {
    if (b.sides[i] >= 3) {
      mode_ = kPolygons;
      setup_.stride = std::max(setup_.stride, b.sides[i]);
    } else if (b.h[i] > 0 && mode_ == kDisks) {
      mode_ = kSegments;
    }
  }
  if (mode_ == kSegments) {
    scratch_.inv_h2.resize(b.size());
    for (int i = 0; i < b.size(); ++i) scratch_.inv_h2[i] = b.h[i] > 0 ? 1.0 / (b.h[i] * b.h[i]) : 0.0;
  }
  // The path: the scalar loops, or with contact.simd the vector ones where the scene's shapes have them.
  const int law = contact_laws().Names::at(p.law, "contact law");
  scalar_passes(law, friction_, mode_, passes_);
  if (setup_.simd && mode_ == kPolygons) polygon_passes(law, friction_, passes_);
  else if (setup_.simd) vector_passes(law, friction_, mode_, passes_);
}

void Contacts::compute(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
                       std::vector<ContactRecord>* records) {
  violation_ = {};
  if (records) {
    records->clear();
    passes_.kernel_record(setup_, b, walls, list, dt_xi, records, violation_, scratch_);
  } else if (threads_ > 1) {
    compute_threaded(b, walls, list, dt_xi);
  } else {
    passes_.kernel(setup_, b, walls, list, dt_xi, nullptr, violation_, scratch_);
  }
}

}  // namespace exitflow

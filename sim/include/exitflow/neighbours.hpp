// Stage 1, neighbour search: a cell grid feeding a Verlet list with a skin, O(N).
//
// Cells are as wide as the largest interaction range (2 R_max + extra_range + skin, R = bounding radius
// h + r; extra_range: the largest range of the scene's forces at a distance, distance_forces.hpp, 0
// when it has none), so a particle's candidates are in its own and the 8 surrounding cells. The list
// keeps, for each particle i, its candidates j > i with |x_i - x_j| < R_i + R_j + extra_range + skin,
// and the walls within R_i + r_w + extra_range + skin (stored as j = -1 - wall). It is rebuilt when some particle has moved more than skin/2 since the last
// build (rotation cannot bring a stadium closer than its bounding circle), or when particles were
// added, parked or re-injected. Polydispersity 1:3 or aspect ratio 5 only change the constant.
//
// Renumbering by cell (contact.sort_every, World): `cell_order` gives the bodies in the order of the
// grid's cells (x fastest), so that partners are near in memory whatever order a long discharge has
// left them in; the World moves every per-body array to that order (Bodies' permute), the list's
// springs with `renumber`, then builds.
//
// Contact history lives IN the list: one tangential spring xi per entry (a flat array, no hash map),
// carried over to the new list at every rebuild by merging the old and new sorted rows of i.
#pragma once

#include <algorithm>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/checkpoint.hpp"

namespace exitflow {

// kg, the mass of the contact laws' dashpots for bodies of masses m_i and m_j (m_j = 0: a wall), as
// contact.damping_mass says (params.hpp): the reduced mass m_i m_j / (m_i + m_j), or (mean) the mean
// mass (m_i + m_j) / 2; m_i against a wall.
inline double dashpot_mass(bool mean, double m_i, double m_j) {
  if (m_j == 0) return m_i;
  return mean ? 0.5 * (m_i + m_j) : m_i * m_j / (m_i + m_j);
}

struct PairList {
  std::vector<int> start;  // row i is [start[i], start[i+1])
  std::vector<int> i;      // row of each entry (so a step can run over the entries as one flat loop)
  std::vector<int> j;      // partner: j > i a particle, j < 0 the wall -1 - j; sorted within a row
  std::vector<double> m_ij;  // kg, the pair's dashpot_mass (m_ij, or the mean mass): saves a division per contact
  std::vector<double> xi;  // m, tangential spring of the contact (empty when the scene has no friction)
  long version = 0;        // incremented at every rebuild (lets users cache structures derived from j)
  int rows() const { return static_cast<int>(start.size()) - 1; }
};

class Neighbours {
 public:
  // `keep_history`: carry xi across rebuilds (the scene has friction). `extra_range` (m): the surface
  // gap up to which forces at a distance act (0: contacts only).
  Neighbours(double skin, bool keep_history, double extra_range = 0.0)
      : skin_(skin), range_(extra_range), keep_history_(keep_history) {}

  // Rebuild if needed (or if `force`); returns true when the list was rebuilt.
  bool update(const Bodies& b, const std::vector<Wall>& walls, bool force);
  // The same in two steps, for a caller that renumbers the bodies in between.
  bool needs_rebuild(const Bodies& b, bool force) const;
  void build(const Bodies& b, const std::vector<Wall>& walls);
  // The active bodies' indices in cell order, then the parked ones (a permutation of 0..n-1).
  std::vector<int> cell_order(const Bodies& b);
  // The bodies were moved: body i is now new_index[i]. Renumbers the list's springs for the next build.
  void renumber(const std::vector<int>& new_index);
  const PairList& list() const { return list_; }
  PairList& list() { return list_; }
  long rebuilds() const { return rebuilds_; }
  double skin() const { return skin_; }
  double extra_range() const { return range_; }
  int threads = 1;  // contact.threads: the displacement check and the build (grid and rows)
  bool mean_mass = false;  // contact.damping_mass: particle (the list's m_ij is then the mean mass)
  // Checkpoints: the list (pairs, order, contact history, version), the rebuild count and the
  // positions of the last build, so that a resumed run rebuilds at the same steps.
  void save(CheckpointOut& out) const;
  void load(CheckpointIn& in);

 private:
  struct Grid {
    double xmin = 0, ymin = 0, cell = 1;  // m
    int nx = 1, ny = 1;
    void cell_of(const Bodies& b, int i, int& cx, int& cy) const {
      cx = std::min(nx - 1, static_cast<int>((b.x[i] - xmin) / cell));
      cy = std::min(ny - 1, static_cast<int>((b.y[i] - ymin) / cell));
    }
  };
  void grid(const Bodies& b);  // the counting-sort grid over the active bodies
  int build_threads(int n) const { return std::max(1, std::min(threads, n / 2048 + 1)); }  // small lists: one
  double skin_, range_;
  bool keep_history_;
  long rebuilds_ = 0;
  PairList list_, old_;
  std::vector<double> x0_, y0_;        // positions at the last build
  Grid g_;
  std::vector<SegmentScreen> wall_screens_;  // build(): the walls' screening form (geometry.hpp)
  std::vector<int> cell_start_, cell_items_;  // counting-sort grid
  std::vector<int> cell_index_, cell_fill_;   // grid(): each body's cell (-1 parked), each part's next slot per cell
  std::vector<std::vector<int>> block_j_;      // partners of each thread's block of rows (threads > 1)
};

}  // namespace exitflow

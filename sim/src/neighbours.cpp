// Stage 1, neighbour search. See neighbours.hpp.
#include "exitflow/neighbours.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "exitflow/parallel.hpp"

namespace exitflow {

bool Neighbours::update(const Bodies& b, const std::vector<Wall>& walls, bool force) {
  const bool need = needs_rebuild(b, force);
  if (need) build(b, walls);
  return need;
}

bool Neighbours::needs_rebuild(const Bodies& b, bool force) const {
  const int n = b.size();
  if (force || static_cast<int>(x0_.size()) != n) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  return any_index(threads, n, [&](int i) {
    const double dx = b.x[i] - x0_[i], dy = b.y[i] - y0_[i];
    return dx * dx + dy * dy > limit2;
  });
}

// The grid by parts of consecutive bodies, one per thread: their bounds, each body's cell and the
// parts' counts per cell, then (serially, per cell) where each part's bodies of the cell begin, then
// each part fills its slots in index order. A cell holds part 0's bodies before part 1's, each part's
// in ascending index: ascending i within a cell whatever the thread count, as one serial pass.
void Neighbours::grid(const Bodies& b) {
  const int n = b.size(), T = build_threads(n);
  struct Bounds {
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, rmax = 0;
  };
  std::vector<Bounds> part(T);
  for_each_part(T, n, [&](int t, int i0, int i1) {
    Bounds q;
    for (int i = i0; i < i1; ++i) {
      if (!b.active[i]) continue;
      q.xmin = std::min(q.xmin, b.x[i]);
      q.xmax = std::max(q.xmax, b.x[i]);
      q.ymin = std::min(q.ymin, b.y[i]);
      q.ymax = std::max(q.ymax, b.y[i]);
      q.rmax = std::max(q.rmax, b.h[i] + b.r[i]);
    }
    part[t] = q;
  });
  Bounds all;  // min and max: the same whatever the parts
  for (const Bounds& q : part) {
    all.xmin = std::min(all.xmin, q.xmin);
    all.xmax = std::max(all.xmax, q.xmax);
    all.ymin = std::min(all.ymin, q.ymin);
    all.ymax = std::max(all.ymax, q.ymax);
    all.rmax = std::max(all.rmax, q.rmax);
  }
  g_.xmin = all.xmin;
  g_.ymin = all.ymin;
  g_.cell = 2 * all.rmax + range_ + skin_;
  g_.nx = all.xmax >= all.xmin ? static_cast<int>((all.xmax - all.xmin) / g_.cell) + 1 : 1;
  g_.ny = all.ymax >= all.ymin ? static_cast<int>((all.ymax - all.ymin) / g_.cell) + 1 : 1;
  const int nx = g_.nx;
  const size_t cells = static_cast<size_t>(g_.nx) * g_.ny;
  cell_index_.resize(n);
  cell_fill_.resize(T * cells);
  for_each_part(T, n, [&](int t, int i0, int i1) {
    int* count = &cell_fill_[t * cells];
    std::fill(count, count + cells, 0);
    for (int i = i0; i < i1; ++i) {
      if (!b.active[i]) {
        cell_index_[i] = -1;
        continue;
      }
      int cx, cy;
      g_.cell_of(b, i, cx, cy);
      cell_index_[i] = cy * nx + cx;
      ++count[cy * nx + cx];
    }
  });
  cell_start_.resize(cells + 1);
  int next = 0;
  for (size_t c = 0; c < cells; ++c) {
    cell_start_[c] = next;
    for (int t = 0; t < T; ++t) {
      int& slot = cell_fill_[t * cells + c];  // part t's count of cell c becomes its first slot there
      const int count = slot;
      slot = next;
      next += count;
    }
  }
  cell_start_[cells] = next;
  cell_items_.resize(next);
  for_each_part(T, n, [&](int t, int i0, int i1) {
    int* fill = &cell_fill_[t * cells];
    for (int i = i0; i < i1; ++i)
      if (cell_index_[i] >= 0) cell_items_[fill[cell_index_[i]]++] = i;
  });
}

std::vector<int> Neighbours::cell_order(const Bodies& b) {
  grid(b);
  // The grid's own order, cell by cell with x fastest, and the parked bodies last in index order.
  // Measured against the grid's shorter side fastest (the wide silo's 25 rows: partners about 25 bodies
  // apart instead of a row of cells), x fastest took 27-30 against 32-38 ns per particle-step at 10^5 and
  // 43 against 51 at 10^6 (docs/performance.md, round two, part six).
  std::vector<int> order(cell_items_);
  order.reserve(b.size());
  for (int i = 0; i < b.size(); ++i)
    if (!b.active[i]) order.push_back(i);
  return order;
}

void Neighbours::renumber(const std::vector<int>& new_index) {
  if (!keep_history_ || list_.rows() != static_cast<int>(new_index.size())) return;  // build() carries nothing
  // Each entry (i, j, xi) becomes (i', j') = (new_index[i], new_index[j]) with i' < j'. Swapping i and j
  // flips the normal and the tangent t = (-n_y, n_x) together, so xi (the relative displacement of i
  // along t, contacts_entry.hpp) keeps its value and sign. Rows are then sorted by j again, as build()'s merge
  // expects of the old list; it reads only start, j and xi, so i and m_ij are left empty until that build.
  const int n = list_.rows();
  const size_t m = list_.j.size();
  std::vector<int> row(m), col(m), start(n + 1, 0);
  for (size_t k = 0; k < m; ++k) {
    int a = new_index[list_.i[k]], c = list_.j[k] < 0 ? list_.j[k] : new_index[list_.j[k]];
    if (c >= 0 && c < a) std::swap(a, c);
    row[k] = a;
    col[k] = c;
    ++start[a + 1];
  }
  for (int r = 0; r < n; ++r) start[r + 1] += start[r];
  std::vector<std::pair<int, double>> entries(m);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t k = 0; k < m; ++k) entries[fill[row[k]]++] = {col[k], list_.xi[k]};
  for (int r = 0; r < n; ++r) std::sort(entries.begin() + start[r], entries.begin() + start[r + 1]);
  list_.start = start;
  for (size_t k = 0; k < m; ++k) {
    list_.j[k] = entries[k].first;
    list_.xi[k] = entries[k].second;
  }
  list_.i.clear();
  list_.m_ij.clear();
}

void Neighbours::build(const Bodies& b, const std::vector<Wall>& walls) {
  ++rebuilds_;
  const int n = b.size();
  x0_ = b.x;
  y0_ = b.y;

  grid(b);
  const int nx = g_.nx, ny = g_.ny;
  // The walls' test as a screening distance (no division or square root per body and wall), with
  // kScreenMargin: it keeps every wall the exact distance keeps, and at most adds one that lies within
  // 1e-9 of the reach, which cannot come to touch before the next build.
  wall_screens_.resize(walls.size());
  for (size_t w = 0; w < walls.size(); ++w) wall_screens_[w] = screen_of(walls[w].a, walls[w].b);
  std::swap(old_, list_);
  // The rows, built by blocks of consecutive i (one per thread) and joined in the order of i: the list
  // is the same whatever the thread count. Each row depends only on the grid and the positions.
  auto build_row = [&](int i, std::vector<int>& row) {
    row.clear();
    if (!b.active[i]) return;
    const double ri = b.h[i] + b.r[i];
    const Vec2 pi{b.x[i], b.y[i]};
    for (size_t w = 0; w < walls.size(); ++w) {
      if (!walls[w].enabled) continue;
      const double reach = (ri + walls[w].r + range_ + skin_) * (1 + kScreenMargin);
      if (distance2(wall_screens_[w], pi) < reach * reach) row.push_back(-1 - static_cast<int>(w));
    }
    int cx, cy;
    g_.cell_of(b, i, cx, cy);
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy)
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx) {
        const int c = gy * nx + gx;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int j = cell_items_[k];
          if (j <= i) continue;
          const double reach = ri + b.h[j] + b.r[j] + range_ + skin_;
          const double dx = b.x[j] - b.x[i], dy = b.y[j] - b.y[i];
          if (dx * dx + dy * dy < reach * reach) row.push_back(j);
        }
      }
    std::sort(row.begin(), row.end());
  };
  const int T = build_threads(n);
  list_.start.assign(n + 1, 0);
  if (T == 1) {
    list_.j.clear();
    std::vector<int> row;
    for (int i = 0; i < n; ++i) {
      list_.start[i] = static_cast<int>(list_.j.size());
      build_row(i, row);
      list_.j.insert(list_.j.end(), row.begin(), row.end());
    }
  } else {
    block_j_.resize(T);
    std::vector<size_t> offset(T + 1, 0);
#pragma omp parallel num_threads(T)
    {
      const int t = omp_get_thread_num();
      const int lo = static_cast<int>(static_cast<long>(n) * t / T), hi = static_cast<int>(static_cast<long>(n) * (t + 1) / T);
      std::vector<int>& out = block_j_[t];
      out.clear();
      std::vector<int> row;
      for (int i = lo; i < hi; ++i) {
        list_.start[i] = static_cast<int>(out.size());  // within the block; shifted below
        build_row(i, row);
        out.insert(out.end(), row.begin(), row.end());
      }
#pragma omp barrier
#pragma omp single
      {
        for (int u = 0; u < T; ++u) offset[u + 1] = offset[u] + block_j_[u].size();
        list_.j.resize(offset[T]);
      }
      for (int i = lo; i < hi; ++i) list_.start[i] += static_cast<int>(offset[t]);
      std::copy(out.begin(), out.end(), list_.j.begin() + static_cast<std::ptrdiff_t>(offset[t]));
    }
  }
  list_.start[n] = static_cast<int>(list_.j.size());
  list_.i.resize(list_.j.size());
  list_.m_ij.resize(list_.j.size());
  for_each_index(T, n, [&](int i) {
    for (int k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      const int j = list_.j[k];
      list_.i[k] = i;
      list_.m_ij[k] = dashpot_mass(mean_mass, b.m[i], j < 0 ? 0.0 : b.m[j]);
    }
  });
  list_.version = old_.version + 1;

  // Carry the tangential springs over: rows of i in the old and new list are both sorted by j.
  list_.xi.assign(keep_history_ ? list_.j.size() : 0, 0.0);
  if (keep_history_ && old_.rows() == n && !old_.xi.empty()) {
    for_each_index(T, n, [&](int i) {
      int o = old_.start[i];
      const int oend = old_.start[i + 1];
      for (int k = list_.start[i]; k < list_.start[i + 1] && o < oend; ++k) {
        while (o < oend && old_.j[o] < list_.j[k]) ++o;
        if (o < oend && old_.j[o] == list_.j[k]) list_.xi[k] = old_.xi[o];
      }
    });
  }
}

void Neighbours::save(CheckpointOut& out) const {
  out.put(list_.start);
  out.put(list_.i);
  out.put(list_.j);
  out.put(list_.m_ij);
  out.put(list_.xi);
  out.put(list_.version);
  out.put(rebuilds_);
  out.put(x0_);
  out.put(y0_);
}

void Neighbours::load(CheckpointIn& in) {
  in.get(list_.start);
  in.get(list_.i);
  in.get(list_.j);
  in.get(list_.m_ij);
  in.get(list_.xi);
  in.get(list_.version);
  in.get(rebuilds_);
  in.get(x0_);
  in.get(y0_);
  if (list_.i.size() != list_.j.size() || list_.m_ij.size() != list_.j.size() || list_.start.empty() ||
      static_cast<size_t>(list_.start.back()) != list_.j.size() || x0_.size() != y0_.size() ||
      list_.xi.size() != (keep_history_ ? list_.j.size() : 0))
    in.fail("the neighbour list's arrays disagree in length");
}

}  // namespace exitflow

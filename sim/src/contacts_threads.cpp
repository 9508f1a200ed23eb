// Stage 2, contacts: the threaded step (contact.threads > 1; contacts.hpp says how the rows are
// shared and why the result is bit-identical to one thread). The loops it runs are the scene's path's
// (Contacts::Passes: cross, rows).
#include <omp.h>

#include <numeric>

#include "contacts_entry.hpp"
#include "exitflow/parallel.hpp"

namespace exitflow {

// The shares of the next cut from the time each thread spent in its own rows since the last one: a
// thread's rows cost busy_[t] / width, and the new widths are proportional to the inverse, so equal
// time if that cost per unit of estimated work stays. Half of the change is taken at a time (a step
// that happened to be slow moves the cut only half way), and no thread gets less than 1 / (8 T).
void Contacts::rebalance() {
  const int T = threads_;
  std::vector<double> rate(T);
  double sum = 0;
  for (int t = 0; t < T; ++t) {
    const double width = share_[t + 1] - share_[t];
    if (busy_[t] <= 0) return;  // no step since the last cut
    rate[t] = width / busy_[t];
    sum += rate[t];
  }
  const double floor = 1.0 / (8 * T);
  double total = 0;
  for (int t = 0; t < T; ++t) {
    rate[t] = std::max(floor, 0.5 * (share_[t + 1] - share_[t]) + 0.5 * rate[t] / sum);
    total += rate[t];
  }
  for (int t = 0; t < T; ++t) share_[t + 1] = share_[t] + rate[t] / total;
  share_[T] = 1.0;
  busy_.assign(T, 0.0);
}

void Contacts::compute_threaded(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi) {
  const int n = b.size(), T = threads_;
  const int entries = list.start[n];
  compute_shapes(b, walls, scratch_, mode_, setup_.stride);
  if (tversion_ != list.version || static_cast<int>(tstart_.size()) != n + 1) {
    // Thread t owns rows [cut_[t], cut_[t+1]). Any cut gives the same result, bit for bit; the cut
    // only decides how long each thread takes. The rows are weighed by an estimate of their work, 1 per
    // entry (pass 1) plus 4 per entry that passes the broad test now (pass 2, the narrow phase and the
    // law), so that a pile dense in some rows and loose in others starts balanced. Thread t gets the
    // fraction share_[t+1] - share_[t] of that work, and the shares follow the measured time: entries
    // of equal estimate differ in cost (a wall entry takes the scalar path and costs several kept disk
    // pairs; the wide silo's bottom row lies on the floor), and equal estimates left thread 0 1.5x
    // slower than thread 1 at 10^5 disks (docs/performance.md, round two, part seven).
    // Its cross entries are those whose partner lies in a later thread's rows; tstart_/tentry_ index
    // them by partner p, in increasing row order (the order in which the serial loop adds them to f_p).
    // The estimate row by row on the threads (it reads every entry, as pass 1 does), then summed.
    std::vector<long>& work = work_;
    work.assign(n + 1, 0);
    for_each_index(T, n, [&](int i) {
      long w = 0;
      for (int k = list.start[i]; k < list.start[i + 1]; ++k) w += 1 + 4 * may_touch_any(mode_, b, list, scratch_, k);
      work[i + 1] = w;
    });
    std::partial_sum(work.begin(), work.end(), work.begin());
    rebalance();
    cut_.assign(T + 1, n);
    cut_[0] = 0;
    for (int t = 1; t < T; ++t) {
      const long target = std::lround(static_cast<double>(work[n]) * share_[t]);
      cut_[t] = static_cast<int>(std::lower_bound(work.begin(), work.end(), target) - work.begin());
      cut_[t] = std::clamp(cut_[t], cut_[t - 1], n);
    }
    cross_.clear();
    tstart_.assign(n + 1, 0);
    for (int t = 0; t < T; ++t)
      for (int i = cut_[t]; i < cut_[t + 1]; ++i) {
        const int k0 = list.start[i], k1 = list.start[i + 1];
        if (k0 == k1 || list.j[k1 - 1] < cut_[t + 1]) continue;  // a row is sorted by j: its last is its largest
        for (int k = k0; k < k1; ++k)
          if (list.j[k] >= cut_[t + 1]) {
            cross_.push_back(k);
            ++tstart_[list.j[k] + 1];
          }
      }
    for (int p = 0; p < n; ++p) tstart_[p + 1] += tstart_[p];
    tentry_.resize(tstart_[n]);
    std::vector<int>& fill = fill_;
    fill.assign(tstart_.begin(), tstart_.end() - 1);
    for (int k : cross_) tentry_[fill[list.j[k]]++] = k;
    tversion_ = list.version;
  }
  pair_f_.resize(4 * static_cast<size_t>(entries));
  touched_.resize(entries);
  scratch_.cand.resize(entries);
  std::vector<OverlapViolation>& viol = thread_violations_;
  viol.assign(2 * T, OverlapViolation{});  // no allocation after the first step
  // One parallel region (OpenMP keeps its threads between steps).
#pragma omp parallel num_threads(T)
  {
    const int t = omp_get_thread_num();
    // Phase 1: the cross entries, results stored per entry, shared evenly by the threads (they lie in
    // every row block but the last, so by blocks the last thread had none: with two threads, thread 1
    // waited while thread 0 ran them all).
    const int nc = static_cast<int>(cross_.size()), c0 = nc * t / T, c1 = nc * (t + 1) / T;
    passes_.cross(setup_, b, walls, list, dt_xi, cross_.data() + c0, c1 - c0, viol[2 * t], scratch_, pair_f_.data(),
                  touched_.data());
#pragma omp barrier
    // Phase 2, own rows only: f_p starts with the cross entries of earlier threads' rows where p is the
    // partner (in row order), then the serial loop over the own rows continues it.
    const int r0 = cut_[t], r1 = cut_[t + 1];
    const double started = omp_get_wtime();
    for (int p = r0; p < r1; ++p) {
      double fx = 0.0, fy = 0.0, tq = 0.0;
      for (int e = tstart_[p]; e < tstart_[p + 1]; ++e) {
        const int k = tentry_[e];
        if (!touched_[k]) continue;
        fx -= pair_f_[4 * k];
        fy -= pair_f_[4 * k + 1];
        tq -= pair_f_[4 * k + 3];
      }
      b.fx[p] = fx;
      b.fy[p] = fy;
      b.tq[p] = tq;
    }
    passes_.rows(setup_, b, walls, list, dt_xi, r0, r1, viol[2 * t + 1], scratch_,
                 scratch_.cand.data() + list.start[r0], pair_f_.data(), touched_.data());
    busy_[t] += omp_get_wtime() - started;
  }
  // The largest violation.
  for (const OverlapViolation& v : viol)
    if (v.found && v.ratio > violation_.ratio) violation_ = v;
}


}  // namespace exitflow

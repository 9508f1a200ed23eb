// Loops over the particles on `threads` threads (OpenMP, static schedule: thread t always gets the
// same block of indices), or as a plain loop with one thread.
//
// Why not `#pragma omp parallel for if (threads > 1)`: with the clause false, OpenMP still enters
// libgomp at every loop, which sets up a team of one and, once a pool of threads exists, wakes it
// through a futex system call. At six such loops per step that was 15-17 % of a one-thread 600-disk
// step (perf, docs/performance.md); the plain loop costs nothing.
#pragma once

namespace exitflow {

template <class F>
inline void for_each_index(int threads, int n, F&& f) {
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) f(i);
}

// f(t, i0, i1) for block t of `threads` consecutive blocks covering [0, n), block t on thread t (one
// block with one thread): for loops that keep a result per block.
template <class F>
inline void for_each_part(int threads, int n, F&& f) {
  if (threads <= 1) {
    f(0, 0, n);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int t = 0; t < threads; ++t) f(t, static_cast<int>(static_cast<long>(n) * t / threads),
                                      static_cast<int>(static_cast<long>(n) * (t + 1) / threads));
}

// f(i0, i1) over `threads` consecutive blocks covering [0, n) (one block with one thread). For loops
// written as kernels over raw arrays (integrate.cpp, driving.cpp): passed by value as restrict
// pointers, the arrays and constants cannot alias each other, so the compiler neither reloads a
// constant after each store nor gives up vectorising for fear that x and vx overlap.
template <class F>
inline void for_each_block(int threads, int n, F&& f) {
  for_each_part(threads, n, [&f](int, int i0, int i1) { f(i0, i1); });
}

// Whether pred(i) holds for some i in [0, n) (every i may be evaluated).
template <class P>
inline bool any_index(int threads, int n, P&& pred) {
  bool any = false;
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) any = any | pred(i);  // no branch: the common answer is "none"
    return any;
  }
#pragma omp parallel for num_threads(threads) schedule(static) reduction(| : any)
  for (int i = 0; i < n; ++i) any = any | pred(i);  // no branch, as above
  return any;
}

}  // namespace exitflow

// two-cores: what two threads can gain on this machine, apart from exitflow. Verlet's kick and drift
// (the same loops as integrate.cpp) over 10^5 bodies, on one thread and on two (static halves), 2000
// steps each:
//   alone              nothing else touches the arrays between steps;
//   serial write of f  one thread writes every body's force between steps (as a serial stage would);
//   serial read of x   one thread reads every body's position between steps (as a serial scan would);
//   1 step in 10       the same read, one step in ten (as the serial grid of a list build).
// On the project's 2-core VM (docs/performance.md, round two, part six) two threads took 1.9x less time
// alone, but MORE time than one thread after a serial pass: the other thread's half of the arrays moves
// between the cores' caches at every step. Run: build/two-cores
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <vector>

int main() {
  const int n = 100000, steps = 2000;
  std::vector<double> x(n, 1), y(n, 1), th(n, 0), vx(n, 0.1), vy(n, 0.1), w(n, 0), fx(n, 1), fy(n, 1), tq(n, 0),
      im(n, 1), iI(n, 1);
  const double h = 1e-6;
  const char* names[] = {"alone", "serial write of f", "serial read of x", "1 step in 10"};
  double sink = 0;
  std::printf("%-18s %12s %12s %9s\n", "between steps", "1 thread", "2 threads", "speed-up");
  for (int mode = 0; mode < 4; ++mode) {
    double ns[3] = {0, 0, 0};
    for (int T : {1, 2}) {
      double spent = 0;
      for (int s = 0; s < steps; ++s) {
        const auto a = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(T) schedule(static)
        for (int t = 0; t < T; ++t) {
          const int i0 = static_cast<int>(static_cast<long>(n) * t / T), i1 = static_cast<int>(static_cast<long>(n) * (t + 1) / T);
          for (int i = i0; i < i1; ++i) {
            vx[i] += h * fx[i] * im[i];
            vy[i] += h * fy[i] * im[i];
            w[i] += h * tq[i] * iI[i];
          }
          for (int i = i0; i < i1; ++i) {
            x[i] += h * vx[i];
            y[i] += h * vy[i];
            th[i] += h * w[i];
          }
        }
        spent += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
        if (mode == 1)
          for (int i = 0; i < n; ++i) fx[i] = 1e-3 * x[i], fy[i] = 1e-3 * y[i], tq[i] = 1e-3 * w[i];
        if (mode == 2 || (mode == 3 && s % 10 == 0))
          for (int i = 0; i < n; ++i) sink += x[i] + y[i];
      }
      ns[T] = 1e9 * spent / steps / n;
    }
    std::printf("%-18s %9.2f ns %9.2f ns %8.2fx\n", names[mode], ns[1], ns[2], ns[1] / ns[2]);
  }
  return x[3] + sink > 0 ? 0 : 1;
}

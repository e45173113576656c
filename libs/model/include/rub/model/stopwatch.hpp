#pragma once
// Stopwatch: wall-clock and process CPU seconds (all threads) since it was
// started, for the timings that reports and benchmarks print. CPU time is the
// steadier figure on a shared machine.

#include <time.h>

#include <chrono>

namespace rub {

class Stopwatch {
 public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(cpu_now()) {}
  double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
  }
  double cpu_s() const { return cpu_now() - cpu_; }
  void stop(double* wall, double* cpu) const {
    *wall = wall_s();
    *cpu = cpu_s();
  }
  static double cpu_now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

}  // namespace rub

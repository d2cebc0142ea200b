// bench_stats.h: what every benchmark reports over its repeats (docs/performance.md): the
// minimum and the median, from samples taken in the same run.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace rayster::app {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Stats {
  double min = 0.0, median = 0.0;  // in the samples' unit
};

inline Stats stats(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  const double median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  return {samples.front(), median};
}

}  // namespace rayster::app

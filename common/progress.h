// progress.h: a progress line for long work, shown only when stdout is a terminal and only
// once the work has taken longer than a second.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace rayster {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();  // finishes the line if one was drawn
  // Count `n` more units done (thread-safe, cheap).
  void add(std::size_t n = 1);

 private:
  std::string label_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::atomic<long long> last_draw_ms_{0};
  std::mutex draw_mutex_;
  bool tty_;
  bool drawn_ = false;
};

}  // namespace rayster

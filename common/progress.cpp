#include "common/progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace rayster {

namespace {
constexpr long long kQuietMs = 1000;  // say nothing for work that takes less than a second
constexpr long long kRedrawMs = 100;
}  // namespace

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      tty_(isatty(STDOUT_FILENO) != 0) {}

Progress::~Progress() {
  if (drawn_) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    fmt::print("\r{}: 100% ({:.1f} s)\n", label_, s);
    std::fflush(stdout);
  }
}

void Progress::add(std::size_t n) {
  const std::size_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
  if (!tty_ || total_ == 0) return;
  const long long ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::steady_clock::now() - start_)
                           .count();
  if (ms < kQuietMs || ms - last_draw_ms_.load(std::memory_order_relaxed) < kRedrawMs) return;
  std::unique_lock lock(draw_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // another thread is drawing
  last_draw_ms_ = ms;
  drawn_ = true;
  fmt::print("\r{}: {:3d}%", label_, int(100.0 * double(done) / double(total_)));
  std::fflush(stdout);
}

}  // namespace rayster

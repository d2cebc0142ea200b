#include "common/memory_budget.h"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>

#include "common/error.h"

namespace rayster {

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t(8) << 30;  // unknown: assume 8 GiB
  return std::uint64_t(pages) * std::uint64_t(page);
}

std::uint64_t default_memory_budget() {
  return std::uint64_t(double(physical_memory_bytes()) * kDefaultMemoryShare);
}

namespace {
std::atomic<std::uint64_t> process_budget{0};  // 0: not set, the default
}  // namespace

void set_memory_budget(std::uint64_t bytes) {
  process_budget = bytes;
}

std::uint64_t memory_budget() {
  const std::uint64_t set = process_budget;
  return set != 0 ? set : default_memory_budget();
}

std::string byte_size_text(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t(1) << 30))
    return fmt::format("{:.1f} GiB", double(bytes) / (1 << 30));
  if (bytes >= (std::uint64_t(1) << 20))
    return fmt::format("{:.1f} MiB", double(bytes) / (1 << 20));
  return fmt::format("{:.1f} KiB", double(bytes) / 1024);
}

std::uint64_t parse_byte_size(const std::string& text, std::string_view option) {
  const auto refuse = [&] {
    return InputError("", std::string(option),
                      fmt::format("expected a size such as 512M or 4G (bytes; K, M, G, T), got "
                                  "\"{}\"",
                                  printable(text, 24)));
  };
  std::size_t end = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &end);
  } catch (const std::exception&) {
    throw refuse();
  }
  std::string unit = text.substr(end);
  for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
  int shift = 0;
  if (!unit.empty() && std::string_view("KMGT").find(unit[0]) != std::string_view::npos) {
    shift = 10 * int(1 + std::string_view("KMGT").find(unit[0]));
    unit.erase(0, 1);
    if (unit == "IB" || unit == "B") unit.clear();
  } else if (unit == "B") {
    unit.clear();
  }
  if (!unit.empty() || !std::isfinite(value) || value <= 0.0) throw refuse();
  const double bytes = std::ldexp(value, shift);
  if (bytes < 1.0 || bytes > 1e18) throw refuse();
  return std::uint64_t(bytes);
}

void check_memory_budget(std::uint64_t needed, std::uint64_t budget, std::string_view what,
                         std::string_view option) {
  if (needed <= budget) return;
  throw InputError(
      "", std::string(option),
      fmt::format(
          "{} needs about {} for its buffers, over the memory budget of {} ({}); use "
          "a smaller size or --memory-budget SIZE",
          what, byte_size_text(needed), byte_size_text(budget),
          budget == default_memory_budget()
              ? fmt::format("half of the machine's {}", byte_size_text(physical_memory_bytes()))
              : "--memory-budget"));
}

}  // namespace rayster

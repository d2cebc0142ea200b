#include "app/options.h"

#include <fmt/core.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <optional>
#include <string>

#include "common/error.h"
#include "common/memory_budget.h"

namespace rayster::app {

int core_count() {
  return std::max(1, tbb::info::default_concurrency());
}

int apply_thread_limit(int threads) {
  // A global_control above the cores makes TBB print a two-line warning on stderr the first
  // time an arena asks for more workers than it has: cap at the cores instead.
  static std::optional<tbb::global_control> limit;
  limit.reset();
  if (threads <= 0) return core_count();
  const int used = std::min(threads, core_count());
  limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(used));
  return used;
}

CLI::Option* add_threads_option(CLI::App& cmd, int& threads) {
  return cmd
      .add_option_function<std::string>(
          "--threads",
          [&threads](const std::string& text) {
            // Parsed here, not by CLI11, whose range message prints the type's limits in full.
            std::size_t end = 0;
            long long n = -1;
            try {
              n = std::stoll(text, &end);
            } catch (const std::exception&) {
              end = 0;
            }
            if (end != text.size() || n < 0 || n > kMaxThreads)
              throw InputError(
                  "", "--threads",
                  fmt::format("expected a whole number in [0, {}] (0: one per core), got \"{}\"",
                              kMaxThreads, printable(text, 24)));
            threads = apply_thread_limit(int(n));
            if (n == 0) threads = 0;
          },
          fmt::format("Worker threads, 0 to {} (0: one per core; more than the machine's cores "
                      "are capped at the cores)",
                      kMaxThreads))
      ->type_name("INT");
}

CLI::Option* add_memory_budget_option(CLI::App& cmd, std::string& text) {
  return cmd
      .add_option_function<std::string>(
          "--memory-budget",
          [&text](const std::string& value) {
            set_memory_budget(parse_byte_size(value, "--memory-budget"));
            text = value;
          },
          "The most memory the command's buffers and meshes may take, e.g. 2G or 512M "
          "(default: half of the machine's memory); more is refused before it is allocated")
      ->type_name("SIZE");
}

CLI::Option* no_empty_path(CLI::Option* option) {
  const std::string name = option->get_name();
  // A validator, not each(): CLI11 turns "" into an empty list for a list option before each().
  return option->check(CLI::Validator(
      [name](std::string& text) -> std::string {
        if (text.empty())
          throw InputError("", name, "the path is empty: give a file name (or leave it out)");
        return "";
      },
      ""));
}

}  // namespace rayster::app

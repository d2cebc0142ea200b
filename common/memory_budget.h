// memory_budget.h: a render refuses, before it allocates, buffers that would not fit the
// memory budget (docs/hardening.md, "Memory budget"), instead of growing until the machine
// swaps or the kernel kills it.
//
// The budget is kDefaultMemoryShare of the machine's physical memory unless --memory-budget
// SIZE gives another. The estimates count the buffers a render holds at once: the colour
// buffer, the AOVs, the hit buffer, the images made for the output files, and --steps' frames.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace rayster {

// The default budget: half of the physical memory.
inline constexpr double kDefaultMemoryShare = 0.5;

std::uint64_t physical_memory_bytes();            // sysconf(_SC_PHYS_PAGES) x the page size
std::uint64_t default_memory_budget();            // kDefaultMemoryShare of it
std::string byte_size_text(std::uint64_t bytes);  // "512.0 MiB", "5.1 GiB"

// "2G", "512M", "100K", "1048576" (bytes; K, M, G, T are powers of 1024, an optional "iB" or
// "B" after them); InputError naming `option` otherwise, or for 0.
std::uint64_t parse_byte_size(const std::string& text, std::string_view option);

// The budget of this process: the default until set_memory_budget (called where a command
// parses --memory-budget, before it loads the scene). What a loader checks that is not handed
// the budget, such as the OBJ loader inside the scene loader.
void set_memory_budget(std::uint64_t bytes);
std::uint64_t memory_budget();

// Throws InputError("", option, ...) when `needed` exceeds `budget`: the message gives what
// needs it (`what`, e.g. "a 8192x8192 render with AOVs"), the size it needed and the budget.
void check_memory_budget(std::uint64_t needed, std::uint64_t budget, std::string_view what,
                         std::string_view option);

}  // namespace rayster

// fuzz_support.h: what every harness shares: an InputError is a clean refusal; any other
// exception escaping a loader is a defect (the program would print it as an internal error).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "common/error.h"

namespace rayster::fuzz {

// Runs `body`; returns normally on success or InputError, aborts (a finding) on anything else.
template <typename Body>
void expect_clean(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace rayster::fuzz

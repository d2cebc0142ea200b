// check_near.h: CHECK_NEAR(got, want) for GLM vectors: component-wise |got - want| <= kEps,
// where kEps is the tolerance the including test file declares; prints both on failure.
#pragma once

#include <catch2/catch.hpp>

#include "common/math.h"

#define CHECK_NEAR(got, want)                                                      \
  do {                                                                             \
    const auto g_ = (got);                                                         \
    const auto w_ = (want);                                                        \
    INFO("got " << rayster::to_string(g_) << ", want " << rayster::to_string(w_)); \
    CHECK(glm::all(glm::lessThanEqual(glm::abs(g_ - w_), decltype(g_)(kEps))));    \
  } while (0)

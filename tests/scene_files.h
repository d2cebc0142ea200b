// scene_files.h: every JSON scene of the repository (scenes/ and tests/data/scenes/), sorted, for
// the tests that run one check over all of them (the reference paths against the fast ones).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace rayster::testing {

inline std::vector<std::string> all_scene_files() {
  std::vector<std::string> paths;
  for (const char* dir : {"/scenes", "/tests/data/scenes"})
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(RAYSTER_SOURCE_DIR) + dir))
      if (entry.path().extension() == ".json") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace rayster::testing

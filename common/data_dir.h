// data_dir.h: where the program's data (the example scenes with their meshes and textures, and
// whatever else it reads at run time) lives: installed, next to the executable in
// ../share/rayster (bin/rayster -> share/rayster/scenes/...), else the source tree it was
// built from (a build that was never installed). README.md, "Installing".
#pragma once

#include <filesystem>
#include <string_view>

namespace rayster {

// The folder holding scenes/ (and the other installed data): the installed share/rayster when
// it exists beside the running executable, else the source tree (RAYSTER_SOURCE_DIR).
std::filesystem::path data_dir();

// data_dir() / relative: "scenes/overlap.json" -> /usr/share/rayster/scenes/overlap.json.
std::filesystem::path data_path(std::string_view relative);

}  // namespace rayster

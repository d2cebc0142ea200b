// input_file.h: the files a scene reads (scene text, OBJ meshes, textures) are read only when
// they are regular files, and only up to a stated size, so that a path naming a device, a FIFO
// or a folder is refused with one message instead of a hang or gigabytes of memory.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace rayster {

// The largest files read (docs/scene-format.md, "Limits"). A scene of a few hundred MB is
// already far beyond what a person writes; an OBJ of 1 GiB is about 20 million triangles.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t(256) << 20;
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(1) << 30;
inline constexpr std::uintmax_t kMaxTextureFileBytes = std::uintmax_t(1) << 30;

// Throws InputError(path, "", ...) unless `path` (following links) is a regular file of at most
// `max_bytes`; `what` names it in the message ("scene", "OBJ file", "texture"). Returns its size.
std::uintmax_t require_regular_file(const std::string& path, std::string_view what,
                                    std::uintmax_t max_bytes);

// The whole file as bytes, after require_regular_file.
std::string read_regular_file(const std::string& path, std::string_view what,
                              std::uintmax_t max_bytes);

// --- Outputs never replace inputs (docs/hardening.md, "Outputs").
//
// Every file require_regular_file accepts (scene, OBJ, MTL, texture, .ray) is remembered by
// its identity, device and inode, for the life of the process: the inputs of this run. A
// command checks each output against them before it renders (one call per output), and
// write_atomically checks once more before it renames a finished file into place.

// The paths of the inputs read so far, in the order first read.
std::vector<std::string> input_files();

// Throws InputError(output, option, ...) when `output` (following links) is the same file as
// one of the inputs read so far, under whatever name (a link, "./x", another folder's path).
// A path that does not exist yet is no input. `option` is e.g. "-o", "--aov".
void check_not_an_input(const std::string& output, std::string_view option);

// The same for the files a command writes into a folder: each input that lies directly in
// `dir` (the folder by identity too) and whose file name matches one of `names` (fnmatch(3)
// patterns, e.g. "report.json", "color_*.png") is refused, naming the file.
void check_folder_not_inputs(const std::string& dir, std::initializer_list<const char*> names,
                             std::string_view option);

}  // namespace rayster

// input_file.h: the files a scene reads (scene text, OBJ meshes, textures) are read only when
// they are regular files, and only up to a stated size, so that a path naming a device, a FIFO
// or a folder is refused with one message instead of a hang or gigabytes of memory.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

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

}  // namespace rayster

#include "common/input_file.h"

#include <fmt/core.h>
#include <fnmatch.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>

#include "common/error.h"

namespace rayster {

namespace fs = std::filesystem;

namespace {

std::string_view kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (std::uintmax_t(1) << 30))
    return fmt::format("{:.1f} GiB", double(bytes) / (1 << 30));
  return fmt::format("{:.1f} MiB", double(bytes) / (1 << 20));
}

// The inputs of this run, by identity (a scene may be read on several threads: `serve`).
struct Identity {
  dev_t dev;
  ino_t ino;
  std::string path;
};
std::mutex inputs_mutex;
std::vector<Identity>& inputs() {
  static std::vector<Identity> all;
  return all;
}

std::optional<Identity> identity_of(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return std::nullopt;
  return Identity{st.st_dev, st.st_ino, path};
}

void remember_input(const std::string& path) {
  const auto id = identity_of(path);
  if (!id) return;
  const std::lock_guard<std::mutex> lock(inputs_mutex);
  auto& all = inputs();
  if (std::none_of(all.begin(), all.end(),
                   [&](const Identity& i) { return i.dev == id->dev && i.ino == id->ino; }))
    all.push_back(*id);
}

// The input `output` is, if any.
std::optional<std::string> input_at(const std::string& output) {
  const auto id = identity_of(output);
  if (!id) return std::nullopt;
  const std::lock_guard<std::mutex> lock(inputs_mutex);
  for (const Identity& i : inputs())
    if (i.dev == id->dev && i.ino == id->ino) return i.path;
  return std::nullopt;
}

}  // namespace

std::vector<std::string> input_files() {
  const std::lock_guard<std::mutex> lock(inputs_mutex);
  std::vector<std::string> paths;
  for (const Identity& i : inputs()) paths.push_back(i.path);
  return paths;
}

void check_not_an_input(const std::string& output, std::string_view option) {
  if (const auto input = input_at(output))
    throw InputError(output, std::string(option),
                     fmt::format("refusing to overwrite {}, which this run reads (as \"{}\"): "
                                 "write the output elsewhere",
                                 *input == output ? "it" : "that file", *input));
}

void check_folder_not_inputs(const std::string& dir, std::initializer_list<const char*> names,
                             std::string_view option) {
  const auto folder = identity_of(dir);
  if (!folder) return;  // not there yet: it holds no input
  for (const std::string& input : input_files()) {
    const fs::path p(input);
    const auto parent = identity_of(p.has_parent_path() ? p.parent_path().string() : ".");
    if (!parent || parent->dev != folder->dev || parent->ino != folder->ino) continue;
    const std::string name = p.filename().string();
    for (const char* pattern : names)
      if (::fnmatch(pattern, name.c_str(), 0) == 0)
        throw InputError(
            dir, std::string(option),
            fmt::format("refusing to write {} into this folder: it would overwrite \"{}\", "
                        "which this run reads; choose another folder",
                        name, input));
  }
}

std::uintmax_t require_regular_file(const std::string& path, std::string_view what,
                                    std::uintmax_t max_bytes) {
  if (path.empty()) throw InputError("", "", fmt::format("the {} path is empty", what));
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found)
    throw InputError(path, "", fmt::format("cannot read {}: {}", what, std::strerror(ENOENT)));
  if (ec) throw InputError(path, "", fmt::format("cannot read {}: {}", what, ec.message()));
  if (status.type() != fs::file_type::regular)
    throw InputError(
        path, "",
        fmt::format("cannot read {}: it is {}, not a file", what, kind_of(status.type())));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", fmt::format("cannot read {}: {}", what, ec.message()));
  if (size > max_bytes)
    throw InputError(path, "",
                     fmt::format("cannot read {}: it is {}, over the limit of {}", what,
                                 size_text(size), size_text(max_bytes)));
  remember_input(path);
  return size;
}

std::string read_regular_file(const std::string& path, std::string_view what,
                              std::uintmax_t max_bytes) {
  const std::uintmax_t size = require_regular_file(path, what, max_bytes);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(path, "",
                     fmt::format("cannot read {}: {}", what,
                                 err != 0 ? std::strerror(err) : "it cannot be opened"));
  }
  std::string bytes(std::size_t(size), '\0');
  in.read(bytes.data(), std::streamsize(size));
  if (std::uintmax_t(in.gcount()) != size)
    throw InputError(path, "", fmt::format("cannot read {}: read error", what));
  return bytes;
}

}  // namespace rayster

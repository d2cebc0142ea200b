#include "common/input_file.h"

#include <fmt/core.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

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

}  // namespace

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

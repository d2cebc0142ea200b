#include "common/data_dir.h"

#include <system_error>

namespace rayster {

namespace fs = std::filesystem;

fs::path data_dir() {
  static const fs::path dir = [] {
    std::error_code ec;
    // Linux: the running executable, whatever the working folder (and however it was called).
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const fs::path installed =
          (exe.parent_path() / ".." / "share" / "rayster").lexically_normal();
      if (fs::is_directory(installed / "scenes", ec)) return installed;
    }
    return fs::path(RAYSTER_SOURCE_DIR);
  }();
  return dir;
}

fs::path data_path(std::string_view relative) {
  return data_dir() / fs::path(relative);
}

}  // namespace rayster

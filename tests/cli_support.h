// cli_support.h: running the built `rayster` program from a test, as a student would, with its
// output captured (shared by the command-line tests of every subcommand).
#pragma once

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace rayster::testing {

namespace fs = std::filesystem;

// A fresh, empty folder for one test, removed afterwards.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag = "cli") {
    std::random_device rd;
    path = fs::temp_directory_path() /
           ("rayster-" + tag + "-test-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
    fs::remove(path.string() + ".stdout", ec);
    fs::remove(path.string() + ".stderr", ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  int exit_code = -1;
  std::string out, err;
};

// Runs `rayster ARGS` with `dir` as the working folder; stdout and stderr are captured to files
// beside (not in) `dir`, so a test can check that nothing was written into it.
inline Run run_rayster(const TempDir& dir, const std::string& args) {
  const fs::path out = dir.path.string() + ".stdout", err = dir.path.string() + ".stderr";
  const std::string command = "cd \"" + dir.path.string() + "\" && \"" + RAYSTER_BINARY + "\" " +
                              args + " >\"" + out.string() + "\" 2>\"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  Run run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_text(out);
  run.err = read_text(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

// Regular files below `dir`.
inline int files_in(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    n += entry.is_regular_file() ? 1 : 0;
  return n;
}

inline int line_count(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// Bad input: exit 2, exactly one line on stderr mentioning `phrase`, nothing written.
inline void check_refused(const std::string& args, const std::string& phrase) {
  TempDir dir;
  const Run r = run_rayster(dir, args);
  INFO("rayster " << args << "\nstderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find(phrase) != std::string::npos);
  CHECK(files_in(dir.path) == 0);
}

}  // namespace rayster::testing

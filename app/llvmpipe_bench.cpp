#include "app/llvmpipe_bench.h"

#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace rayster::app {

namespace {

// This process's environment with `set` (NAME=value entries) replacing or adding variables.
std::vector<std::string> environment_with(const std::vector<std::string>& set) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const std::string& s : set)
      replaced = replaced || entry.compare(0, s.find('=') + 1, s, 0, s.find('=') + 1) == 0;
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), set.begin(), set.end());
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (std::string& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Runs this program with `args` and `env`; returns its stdout. Throws unless it exits 0.
std::string run_self(std::vector<std::string> args, std::vector<std::string> env) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("bench: pipe() failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> argv = c_strings(args), envp = c_strings(env);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw std::runtime_error(
        fmt::format("bench: cannot start a child process: {}", std::strerror(rc)));
  }
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, std::size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format("bench: the llvmpipe child (rayster {}) failed", args[1]));
  return out;
}

}  // namespace

LlvmpipeResult measure_llvmpipe(const std::string& scene, int threads, int repeats,
                                const std::string& shading, bool tunables) {
  std::vector<std::string> set = {fmt::format("LP_NUM_THREADS={}", threads)};
  set.push_back(fmt::format("GLIBC_TUNABLES={}", tunables ? kGlibcTunables : ""));
  const std::string out = run_self({"rayster", "bench", "gl", scene, "--in-process", "--json",
                                    "--repeats", std::to_string(repeats), "--shading", shading},
                                   environment_with(set));
  const nlohmann::json j = nlohmann::json::parse(out);
  LlvmpipeResult r;
  r.threads = j.at("lp_num_threads").get<int>();
  r.frame_ms = {j.at("frame_ms").at("min").get<double>(),
                j.at("frame_ms").at("median").get<double>()};
  r.renderer = j.at("gl_renderer").get<std::string>();
  r.version = j.at("gl_version").get<std::string>();
  r.tunables = j.at("glibc_tunables").get<std::string>();
  return r;
}

}  // namespace rayster::app

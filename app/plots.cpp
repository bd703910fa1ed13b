// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/plots.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#ifndef TESSERA_PLOTS_SCRIPT_DEFAULT
#define TESSERA_PLOTS_SCRIPT_DEFAULT "tools/plots/tessera_plots.py"
#endif

extern char** environ;

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

std::string from_env(const char* name) {
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : std::string();
}

/// The child's exit status, 128 + the signal that ended it, or -1.
int wait_for(pid_t pid) {
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

}  // namespace

std::string plots_script() {
  const std::string script = from_env("TESSERA_PLOTS_SCRIPT");
  return script.empty() ? std::string(TESSERA_PLOTS_SCRIPT_DEFAULT) : script;
}

std::string plots_python() {
  const std::string python = from_env("TESSERA_PYTHON");
  if (!python.empty()) return python;
  std::error_code ec;
  return fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
}

bool make_plots(PlotsMode mode, const std::string& dir) {
  const std::string python = plots_python(), script = plots_script();
  const char* what = mode == PlotsMode::run ? "run" : "study";
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) {
    std::fprintf(stderr,
                 "tessera: --plots: the plot script %s is missing (set TESSERA_PLOTS_SCRIPT to "
                 "tools/plots/tessera_plots.py of the sources); the results are unchanged\n",
                 script.c_str());
    return false;
  }
  std::fprintf(stderr, "tessera: plots: %s %s %s %s\n", python.c_str(), script.c_str(), what,
               dir.c_str());
  std::fflush(stderr);
  std::vector<std::string> argv{python, script, what, dir};
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // The command's own stop handlers are not the plots'.
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, args[0], nullptr, &attributes, args.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    std::fprintf(stderr,
                 "tessera: --plots: cannot start %s: %s (install Python 3 with matplotlib and "
                 "h5py: scripts/setup, or set TESSERA_PYTHON); the results are unchanged\n",
                 python.c_str(), std::strerror(error));
    return false;
  }
  const int status = wait_for(pid);
  if (status != 0) {
    std::fprintf(stderr,
                 "tessera: --plots: the plot script failed (exit %d; its message is above); the "
                 "results are unchanged. Retry with: %s %s %s %s\n",
                 status, python.c_str(), script.c_str(), what, dir.c_str());
    return false;
  }
  std::fprintf(stderr, "report: %s\n", (fs::path(dir) / "report.html").string().c_str());
  return true;
}

int with_plots(bool wanted, PlotsMode mode, const std::string& dir, int status) {
  if (!wanted) return status;
  if (status == 130) {
    std::fprintf(stderr, "tessera: --plots: skipped, the command was interrupted\n");
    return status;
  }
  make_plots(mode, dir);
  return status;
}

}  // namespace tessera::app

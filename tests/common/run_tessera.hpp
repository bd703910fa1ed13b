// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the tessera binary from a test and captures its exit status and output.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tessera::test {

struct CommandResult {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `command` in a shell, stdout and stderr together.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

/// `launcher` goes before the binary (e.g. "mpirun -np 2 ").
inline CommandResult run_tessera_with(const std::string& launcher, const std::string& args) {
  return run_command(std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                     launcher + TESSERA_BINARY + " " + args);
}

inline CommandResult run_tessera(const std::string& args) {
  return run_tessera_with("", args);
}

/// The interpreter tessera's --plots uses (app/plots.hpp): $TESSERA_PYTHON,
/// else /usr/bin/python3 when it exists, else python3 on the PATH.
inline std::string python() {
  if (const char* p = std::getenv("TESSERA_PYTHON"); p && *p) return p;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

/// Starts `tessera ARGS` in the background, waits until `csv` has `lines`
/// lines (header included; at most 30 s), sends `signal` (a kill(1) name:
/// INT, TERM, KILL) and waits for it. The exit status, 128 + the signal's
/// number for a kill, or -1.
inline int signal_after_rows(const std::string& args, const std::filesystem::path& csv, int lines,
                             const std::string& signal) {
  const std::string script =
      std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + TESSERA_BINARY +
      " " + args + " >/dev/null 2>&1 & pid=$!; csv=" + csv.string() +
      "; for i in $(seq 1 600); do [ -f $csv ] && [ $(wc -l < $csv) -ge " + std::to_string(lines) +
      " ] && break; sleep 0.05; done; kill -" + signal + " $pid; wait $pid; exit $?";
  const int raw = std::system(("bash -c '" + script + "'").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh, empty directory under the system temp dir, unique to this
/// process (ctest runs test cases as parallel processes).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tessera_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::string deck_path(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/decks/" + name;
}

}  // namespace tessera::test

// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/study_jobs.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include "io/errors.hpp"

extern char** environ;

namespace tessera::app {

namespace {

std::atomic<bool> g_stop{false};
bool g_forwarded = false;

extern "C" void on_study_stop(int signal) {
  g_stop = true;
  std::signal(signal, SIG_DFL);  // a second one stops the study at once
}

bool plain_shell_word(const std::string& word) {
  if (word.empty()) return false;
  for (char c : word) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_-+=.,/:@%", c) != nullptr;
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::string tessera_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("tessera") : self.string();
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& word : argv) {
    if (!line.empty()) line += ' ';
    if (plain_shell_word(word)) {
      line += word;
      continue;
    }
    line += '\'';
    for (char c : word) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

pid_t start_child(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw IoError(log.string() + ": cannot open the log: " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fd);
  if (error != 0) throw IoError(argv[0] + ": cannot start it: " + std::strerror(error));
  return pid;
}

void handle_study_stop_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, on_study_stop);
}

bool study_stop_requested() {
  return g_stop;
}

ChildExit wait_for_child(const std::vector<pid_t>& running) {
  while (true) {
    if (g_stop && !g_forwarded) {
      // SIGTERM stops a run after its point in progress, with it saved.
      for (pid_t pid : running) ::kill(pid, SIGTERM);
      g_forwarded = true;
    }
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, WNOHANG);
    if (pid > 0) {
      const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
      return {pid, status};
    }
    if (pid < 0 && errno != EINTR) return {};
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace tessera::app

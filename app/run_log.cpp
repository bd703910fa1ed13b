// SPDX-License-Identifier: GPL-3.0-or-later
// run.log by a forked copier rather than a thread: a thread dies with the
// process, so a SIGKILL would lose what it had not yet copied, and it has
// to be joined at exit while MPI may still hold the descriptors.
#include "app/run_log.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <initializer_list>
#include <vector>

#include "io/errors.hpp"

namespace tessera::app {

namespace {

pid_t g_copier = -1;
int g_saved_out = -1, g_saved_err = -1;

/// Writes all of [data, data + n) to fd, giving up on an error (a closed
/// terminal must not stop the log).
void write_all(int fd, const char* data, ssize_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, static_cast<size_t>(n));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;
    data += w;
    n -= w;
  }
}

/// The child: each pipe to its own terminal stream and to the log, until
/// both are closed. Ctrl-C and a hang-up reach the whole process group;
/// the copier ignores them and ends when its writer does.
/// Closes every descriptor above 2 but `keep`: the copier must not hold
/// the output folder's lock (a resume right after a SIGKILL would find
/// the folder locked while the copier drains) nor anything else the parent
/// opened.
void close_all_but(std::initializer_list<int> keep) {
  std::vector<int> open_fds;
  if (DIR* fds = ::opendir("/proc/self/fd")) {
    while (const dirent* e = ::readdir(fds)) {
      const int fd = std::atoi(e->d_name);
      if (fd > 2 && fd != ::dirfd(fds)) open_fds.push_back(fd);
    }
    ::closedir(fds);
  }
  for (int fd : open_fds)
    if (std::find(keep.begin(), keep.end(), fd) == keep.end()) ::close(fd);
}

[[noreturn]] void copy_until_closed(int out_pipe, int err_pipe, int log) {
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT}) std::signal(s, SIG_IGN);
  close_all_but({out_pipe, err_pipe, log, g_saved_out, g_saved_err});
  pollfd fds[2] = {{out_pipe, POLLIN, 0}, {err_pipe, POLLIN, 0}};
  const int targets[2] = {g_saved_out, g_saved_err};
  int open_pipes = 2;
  char buffer[65536];
  while (open_pipes > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fds[k].fd = -1;  // poll ignores negative descriptors
        --open_pipes;
        continue;
      }
      write_all(targets[k], buffer, n);
      write_all(log, buffer, n);
    }
  }
  ::_exit(0);  // not exit(): the parent's atexit handlers are not ours to run
}

/// At exit: the parent's ends closed (its descriptors 1 and 2 back on the
/// terminal), then the copier waited for, so the shell's prompt comes after
/// the last line. A copier kept alive by a descriptor some other child
/// inherited is not waited for past a few seconds: the log is complete once
/// that child closes it.
void finish_run_log() {
  std::fflush(stdout);
  std::fflush(stderr);
  ::dup2(g_saved_out, STDOUT_FILENO);
  ::dup2(g_saved_err, STDERR_FILENO);
  for (int waited_ms = 0; waited_ms < 5000; waited_ms += 10) {
    const pid_t r = ::waitpid(g_copier, nullptr, WNOHANG);
    if (r == g_copier || (r < 0 && errno != EINTR)) return;
    ::usleep(10000);
  }
}

}  // namespace

std::string utc_time_stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

void start_run_log(const std::filesystem::path& path, const std::string& header) {
  if (g_copier >= 0) return;
  const int log =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (log < 0) throw IoError(path.string() + ": cannot open the run log: " + std::strerror(errno));
  write_all(log, header.data(), static_cast<ssize_t>(header.size()));
  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0 || ::pipe2(err_pipe, O_CLOEXEC) != 0) {
    ::close(log);
    throw IoError(path.string() + ": cannot start the run log: " + std::strerror(errno));
  }
  std::fflush(stdout);
  std::fflush(stderr);
  g_saved_out = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  g_saved_err = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  const pid_t pid = ::fork();
  if (pid < 0) throw IoError(path.string() + ": cannot start the run log: " + std::strerror(errno));
  if (pid == 0) {
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    copy_until_closed(out_pipe[0], err_pipe[0], log);
  }
  g_copier = pid;
  ::close(log);
  ::close(out_pipe[0]);
  ::close(err_pipe[0]);
  ::dup2(out_pipe[1], STDOUT_FILENO);  // dup2 clears close-on-exec on the copies
  ::dup2(err_pipe[1], STDERR_FILENO);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  // A pipe would make stdout fully buffered: progress lines must come as
  // they are printed, as on a terminal.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::atexit(finish_run_log);
}

}  // namespace tessera::app

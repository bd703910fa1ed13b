// SPDX-License-Identifier: GPL-3.0-or-later
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "io/detail/atomic.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace detail {
namespace {

// Same directory as the target, so that the final rename never crosses a
// file system (rename is atomic only within one). The pid keeps MPI ranks
// and concurrent runs apart, the counter keeps writers in one process apart;
// the leading dot keeps the temporary out of casual directory listings.
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  const std::string name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                           "-" + std::to_string(++counter);
  return target.parent_path() / name;
}

}  // namespace

TemporaryFile::TemporaryFile(std::filesystem::path target)
    : target_(std::move(target)), temporary_(temporary_name(target_)) {}

TemporaryFile::~TemporaryFile() {
  if (!committed_) {
    std::error_code ignored;  // nothing useful to do if cleanup fails
    std::filesystem::remove(temporary_, ignored);
  }
}

void TemporaryFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) {
    throw IoError("cannot replace " + target_.string() + ": " + ec.message());
  }
  committed_ = true;
}

}  // namespace detail

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  detail::TemporaryFile temporary(path);
  std::ofstream out(temporary.path(), std::ios::binary | std::ios::trunc);
  if (!out) {
    throw IoError("cannot write " + path.string() + ": cannot create " + temporary.path().string() +
                  ": " + std::strerror(errno));
  }
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  out.close();
  // close() reports errors buffered until the last flush (e.g. a full disk).
  if (!out) {
    throw IoError("cannot write " + path.string() + ": writing " + temporary.path().string() +
                  " failed: " + std::strerror(errno));
  }
  temporary.commit();
}

}  // namespace tessera

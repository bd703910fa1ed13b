// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Write-then-rename: every output file is produced under a temporary name in
// its own directory and renamed over the target only once complete, so a
// reader (or a resumed run after a crash) never sees a half-written file.
#include <filesystem>

namespace tessera::detail {

/// A temporary file beside `target`, removed on destruction unless commit()
/// renamed it over the target. Writers create the file at path() themselves.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path target);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::filesystem::path& path() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }

  /// Renames the temporary over the target. Throws IoError naming the target.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace tessera::detail

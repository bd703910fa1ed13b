// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/writers.hpp"
#include "tests/common/test_dirs.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int n_entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(WriteFileAtomically, WritesContentAndLeavesNoTemporary) {
  const fs::path dir = test::test_directory("atomic");
  write_file_atomically(dir / "a.txt", "hello\nworld\n");
  EXPECT_EQ(read_text(dir / "a.txt"), "hello\nworld\n");
  EXPECT_EQ(n_entries(dir), 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, ReplacesLongerOldContent) {
  const fs::path dir = test::test_directory("atomic");
  write_file_atomically(dir / "state.json", std::string(10000, 'x'));
  write_file_atomically(dir / "state.json", "short");
  EXPECT_EQ(read_text(dir / "state.json"), "short");
  EXPECT_EQ(n_entries(dir), 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, WritesBinaryAndEmptyContent) {
  const fs::path dir = test::test_directory("atomic");
  const std::string binary("a\0b\r\n\xff", 6);
  write_file_atomically(dir / "bin", binary);
  EXPECT_EQ(read_text(dir / "bin"), binary);
  write_file_atomically(dir / "bin", "");
  EXPECT_EQ(fs::file_size(dir / "bin"), 0u);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, MissingDirectoryThrowsIoErrorNamingThePath) {
  const fs::path dir = test::test_directory("atomic");
  const fs::path target = dir / "no_such_dir" / "out.txt";
  try {
    write_file_atomically(target, "x");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(n_entries(dir), 0);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, FailedRenameKeepsTargetAndRemovesTemporary) {
  const fs::path dir = test::test_directory("atomic");
  // A non-empty directory cannot be replaced by a file: the rename fails
  // after the temporary was fully written.
  fs::create_directories(dir / "target" / "inside");
  try {
    write_file_atomically(dir / "target", "x");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "target").string()), std::string::npos);
  }
  EXPECT_TRUE(fs::is_directory(dir / "target" / "inside"));
  EXPECT_EQ(n_entries(dir), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera

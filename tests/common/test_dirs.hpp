// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A fresh directory per test case for the files a test writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace tessera::test {

/// An empty directory tessera_PREFIX_TEST_PID in the temp dir, made anew:
/// named after the running test and the process, so test cases run as
/// parallel processes never write into each other's.
inline std::filesystem::path test_directory(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("tessera_" + prefix + "_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace tessera::test

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/writers.hpp"
#include "tests/common/test_dirs.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
  return cells;
}

BiasPoint point(int index, std::vector<double> v, std::vector<double> i, int iterations) {
  BiasPoint p;
  p.index = index;
  p.voltages = std::move(v);
  p.currents = std::move(i);
  p.newton_iterations = iterations;
  return p;
}

const std::vector<std::string> kContacts{"anode", "cathode"};
const std::string kHeader = "V(anode),V(cathode),I(anode),I(cathode),newton_iterations";

TEST(CsvCurveWriter, HeaderHasVoltageThenCurrentColumnsPerContact) {
  const fs::path dir = test::test_directory("csv");
  { CsvCurveWriter writer(dir / "iv.csv", kContacts, false); }
  const auto lines = read_lines(dir / "iv.csv");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(split(lines[0]), (std::vector<std::string>{"V(anode)", "V(cathode)", "I(anode)",
                                                       "I(cathode)", "newton_iterations"}));
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, RowsParseBackToTwelveSignificantDigits) {
  const fs::path dir = test::test_directory("csv");
  const BiasPoint p = point(3, {0.123456789012345, 0}, {-1.23456789012345e-12, 1.5e-3}, 7);
  {
    CsvCurveWriter writer(dir / "iv.csv", kContacts, false);
    writer.append(p);
  }
  const auto lines = read_lines(dir / "iv.csv");
  ASSERT_EQ(lines.size(), 2u);
  const auto cells = split(lines[1]);
  ASSERT_EQ(cells.size(), 5u);
  const std::vector<double> expected{p.voltages[0], p.voltages[1], p.currents[0], p.currents[1],
                                     7.0};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(std::stod(cells[k]), expected[k], 1e-11 * std::abs(expected[k])) << cells[k];
  }
  EXPECT_EQ(cells[0], "0.123456789012");  // %.12g, not more
  EXPECT_EQ(cells[4], "7");
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, EachRowIsOnDiskWhileTheWriterIsOpen) {
  const fs::path dir = test::test_directory("csv");
  CsvCurveWriter writer(dir / "iv.csv", kContacts, false);
  EXPECT_EQ(read_lines(dir / "iv.csv").size(), 1u);
  writer.append(point(0, {0, 0}, {1e-15, -1e-15}, 3));
  auto lines = read_lines(dir / "iv.csv");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "0,0,1e-15,-1e-15,3");
  writer.append(point(1, {0.1, 0}, {2e-9, -2e-9}, 4));
  lines = read_lines(dir / "iv.csv");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2], "0.1,0,2e-09,-2e-09,4");
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, AppendKeepsHeaderAndRows) {
  const fs::path dir = test::test_directory("csv");
  {
    CsvCurveWriter writer(dir / "iv.csv", kContacts, false);
    writer.append(point(0, {0, 0}, {0, 0}, 2));
  }
  {
    CsvCurveWriter writer(dir / "iv.csv", kContacts, true);
    writer.append(point(1, {0.5, 0}, {1e-6, -1e-6}, 5));
  }
  const auto lines = read_lines(dir / "iv.csv");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], kHeader);
  EXPECT_EQ(lines[1], "0,0,0,0,2");
  EXPECT_EQ(lines[2], "0.5,0,1e-06,-1e-06,5");
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, AppendToMissingFileWritesHeader) {
  const fs::path dir = test::test_directory("csv");
  { CsvCurveWriter writer(dir / "iv.csv", kContacts, true); }
  EXPECT_EQ(read_lines(dir / "iv.csv"), std::vector<std::string>{kHeader});
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, WithoutAppendRewritesTheFile) {
  const fs::path dir = test::test_directory("csv");
  {
    CsvCurveWriter writer(dir / "iv.csv", kContacts, false);
    writer.append(point(0, {0, 0}, {0, 0}, 2));
  }
  { CsvCurveWriter writer(dir / "iv.csv", kContacts, false); }
  EXPECT_EQ(read_lines(dir / "iv.csv"), std::vector<std::string>{kHeader});
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, AppendRefusesAFileWithOtherContacts) {
  const fs::path dir = test::test_directory("csv");
  { CsvCurveWriter writer(dir / "iv.csv", {"gate", "drain"}, false); }
  EXPECT_THROW(CsvCurveWriter(dir / "iv.csv", kContacts, true), IoError);
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, AppendDropsAnIncompleteLastRow) {
  const fs::path dir = test::test_directory("csv");
  {
    std::ofstream out(dir / "iv.csv");
    out << kHeader << "\n0,0,0,0,2\n0.1,0,1e-";  // a crash in the middle of a row
  }
  {
    CsvCurveWriter writer(dir / "iv.csv", kContacts, true);
    writer.append(point(1, {0.1, 0}, {1e-9, -1e-9}, 4));
  }
  const auto lines = read_lines(dir / "iv.csv");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], "0,0,0,0,2");
  EXPECT_EQ(lines[2], "0.1,0,1e-09,-1e-09,4");
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, UnopenableFileThrowsIoErrorNamingIt) {
  const fs::path dir = test::test_directory("csv");
  const fs::path path = dir / "missing" / "iv.csv";
  try {
    CsvCurveWriter writer(path, kContacts, false);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(CsvCurveWriter, PointWithMismatchedVoltagesAndCurrentsIsRejected) {
  const fs::path dir = test::test_directory("csv");
  CsvCurveWriter writer(dir / "iv.csv", kContacts, false);
  EXPECT_THROW(writer.append(point(0, {0, 0}, {0}, 1)), std::invalid_argument);
  EXPECT_EQ(read_lines(dir / "iv.csv").size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera

// SPDX-License-Identifier: GPL-3.0-or-later
// The README's main job (scripts/run): decks/nmos_oblique.toml's [study]
// compares the layered and the plain mesh at equal node counts. Each
// variant, meshed as the study runs it, must be well fitted and the two
// node counts within 10% (the cells split in halves, so a mesher change can
// move them apart: then the study's mc values need choosing again).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const std::string kDeck = std::string(TESSERA_SOURCE_DIR) + "/decks/nmos_oblique.toml";

/// Each variant's --set arguments, from `tessera study --list` (one
/// command a line: "... run DECK -o DIR --resume --set K=V ...").
std::vector<std::string> variant_sets(const fs::path& dir) {
  const auto list = test::run_tessera("study " + kDeck + " -o " + dir.string() + " --list");
  EXPECT_EQ(list.status, 0) << list.output;
  std::vector<std::string> variants;
  std::istringstream lines(list.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(" run ") == std::string::npos) continue;
    std::istringstream words(line);
    std::string sets;
    for (std::string word; words >> word;)
      if (word == "--set" && words >> word) sets += " --set " + word;
    variants.push_back(sets);
  }
  return variants;
}

TEST(MainJob, LayeredAndPlainVariantsAreWellFittedAtEqualNodeCounts) {
  const fs::path dir = test::fresh_dir("main_job_nodes");
  const std::vector<std::string> variants = variant_sets(dir);
  ASSERT_EQ(variants.size(), 2u);
  std::vector<double> nodes;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const fs::path out = dir / ("mesh_" + std::to_string(k));
    const auto mesh = test::run_tessera("mesh " + kDeck + " -o " + out.string() + variants[k]);
    ASSERT_EQ(mesh.status, 0) << variants[k] << "\n" << mesh.output;
    std::ifstream in(out / "mesh_report.json");
    const auto report = nlohmann::json::parse(in);
    for (const auto& [check, count] : report["quality"].items())
      if (count.is_number_integer()) EXPECT_EQ(count, 0) << variants[k] << ": " << check;
    nodes.push_back(report["nodes"].get<double>());
  }
  EXPECT_NE(variants[0].find("mesh.layers=true"), std::string::npos) << variants[0];
  EXPECT_NE(variants[1].find("mesh.layers=false"), std::string::npos) << variants[1];
  EXPECT_LT(std::abs(nodes[0] - nodes[1]), 0.1 * std::max(nodes[0], nodes[1]))
      << "layered " << nodes[0] << " nodes, plain " << nodes[1];
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera

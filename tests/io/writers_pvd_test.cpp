// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/writers.hpp"
#include "tests/common/test_dirs.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Listed {
  double timestep;
  std::string file;
};

// Reads the DataSet entries with a plain-text pattern, as a script would.
std::vector<Listed> listed_datasets(const std::string& text) {
  const std::regex pattern("<DataSet timestep=\"([^\"]*)\"[^>]*file=\"([^\"]*)\"");
  std::vector<Listed> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    out.push_back({std::stod((*it)[1]), (*it)[2]});
  }
  return out;
}

TEST(WritePvd, ListsEveryDatasetInOrder) {
  const fs::path dir = test::test_directory("pvd");
  write_pvd(dir / "iv.pvd", {{0.0, "iv_0000.vtu"}, {0.05, "iv_0001.vtu"}, {-1.25, "iv_0002.vtu"}});
  const std::string text = read_text(dir / "iv.pvd");
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("type=\"Collection\""), std::string::npos);
  const auto listed = listed_datasets(text);
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_DOUBLE_EQ(listed[0].timestep, 0.0);
  EXPECT_DOUBLE_EQ(listed[1].timestep, 0.05);
  EXPECT_DOUBLE_EQ(listed[2].timestep, -1.25);
  EXPECT_EQ(listed[0].file, "iv_0000.vtu");
  EXPECT_EQ(listed[2].file, "iv_0002.vtu");
  fs::remove_all(dir);
}

TEST(WritePvd, IsWellFormedXmlWithEscapedNames) {
  const fs::path dir = test::test_directory("pvd");
  write_pvd(dir / "a.pvd", {{0.1, "fields/a&b_<1>.vtu"}, {0.2, "fields/\"q\".vtu"}});
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName((dir / "a.pvd").c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 2);
  EXPECT_STREQ(collection->GetNestedElement(0)->GetAttribute("file"), "fields/a&b_<1>.vtu");
  EXPECT_STREQ(collection->GetNestedElement(1)->GetAttribute("file"), "fields/\"q\".vtu");
  double timestep = 0;
  ASSERT_EQ(collection->GetNestedElement(1)->GetScalarAttribute("timestep", timestep), 1);
  EXPECT_DOUBLE_EQ(timestep, 0.2);
  fs::remove_all(dir);
}

TEST(WritePvd, RewriteReplacesTheList) {
  const fs::path dir = test::test_directory("pvd");
  write_pvd(dir / "iv.pvd", {{0.0, "a.vtu"}, {0.1, "b.vtu"}});
  write_pvd(dir / "iv.pvd", {{0.0, "a.vtu"}, {0.1, "b.vtu"}, {0.2, "c.vtu"}});
  EXPECT_EQ(listed_datasets(read_text(dir / "iv.pvd")).size(), 3u);
  write_pvd(dir / "iv.pvd", {});
  EXPECT_TRUE(listed_datasets(read_text(dir / "iv.pvd")).empty());
  EXPECT_NE(read_text(dir / "iv.pvd").find("</VTKFile>"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera

// SPDX-License-Identifier: GPL-3.0-or-later
// read_msh: the sections of a Gmsh ASCII file, version 2.x or 4.1.
#include <algorithm>
#include <cmath>

#include "io/detail/gmsh.hpp"
#include "io/mesh_files.hpp"

namespace tessera {

namespace {

using namespace io_detail;

/// $MeshFormat: "version file-type data-size"; returns the major version.
int read_format(MeshText& text) {
  if (!text.next() || text.text() != "$MeshFormat")
    text.fail(
        "not a Gmsh mesh: the file must begin with $MeshFormat (Gmsh 1 files are not "
        "supported)");
  text.require_next("the format line (version file-type data-size)");
  text.expect_size(3, "format (version file-type data-size)");
  const double version = text.real(0, "version");
  if (text.integer(1, "file type") != 0)
    text.fail("a binary .msh is not supported: save it as ASCII (Gmsh: Mesh.Binary = 0)");
  int major = 0;
  if (version >= 2 && version < 3) major = 2;
  if (std::abs(version - 4.1) < 1e-9) major = 4;
  if (major == 0)
    text.fail("Gmsh format version " + std::string(text.token(0)) +
              " is not supported: save as version 2.2 or 4.1 (Gmsh: Mesh.MshFileVersion)");
  expect_section_end(text, "MeshFormat");
  return major;
}

/// A section tessera does not read ($NodeData, $Periodic, ...): skipped whole.
void skip_section(MeshText& text, const std::string& name) {
  const int start = text.line();
  while (text.next())
    if (text.text() == "$End" + name) return;
  throw IoError(text.path().string() + ":" + std::to_string(start) + ": the $" + name +
                " section opened here never ends (no $End" + name + ")");
}

void read_section(MeshText& text, GmshData& data, const std::string& name) {
  const bool v4 = data.major == 4;
  if (name == "PhysicalNames") return read_physical_names(text, data);
  if (name == "Entities" && v4) return read_v4_entities(text, data);
  if (name == "Nodes") return v4 ? read_v4_nodes(text, data) : read_v2_nodes(text, data);
  if (name == "Elements") return v4 ? read_v4_elements(text, data) : read_v2_elements(text, data);
  skip_section(text, name);
}

}  // namespace

Mesh read_msh(const std::filesystem::path& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw IoError(path.string() + ": the length scale must be a positive number");
  MeshText text(path);
  GmshData data;
  data.major = read_format(text);
  std::vector<std::string> seen;
  while (text.next()) {
    const std::string_view head = text.token(0);
    if (head.empty() || head.front() != '$' || text.size() != 1)
      text.fail("expected a section such as $Nodes, found " + quote_token(text.text()));
    const std::string name(head.substr(1));
    if (name.rfind("End", 0) == 0) text.fail("$" + name + " closes a section that is not open");
    for (const std::string& s : seen)
      if (s == name && (name == "Nodes" || name == "Elements" || name == "Entities"))
        text.fail("a second $" + name + " section");
    if (name == "Elements" && std::find(seen.begin(), seen.end(), "Nodes") == seen.end())
      text.fail("$Elements comes before $Nodes");
    seen.push_back(name);
    read_section(text, data, name);
  }
  for (const char* required : {"Nodes", "Elements"})
    if (std::find(seen.begin(), seen.end(), required) == seen.end())
      text.fail_file(std::string("has no $") + required + " section");
  return finish_import(to_raw_mesh(data, path, scale));
}

}  // namespace tessera

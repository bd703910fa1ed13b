// SPDX-License-Identifier: GPL-3.0-or-later
// write_tetgen: BASE.node, BASE.ele (region attribute = region index + 1)
// and BASE.face (the region-boundary triangles; boundary marker = contact
// index + 1, 0 for the rest), numbered from 1. TetGen has no names, so
// comment lines "# region 1: silicon" / "# contact 1: anode" carry them;
// TetGen ignores them and read_tetgen reads them back.
#include <charconv>

#include "io/detail/mesh_import.hpp"
#include "io/detail/mesh_text.hpp"
#include "io/mesh_files.hpp"
#include "io/writers.hpp"

namespace tessera {

using io_detail::append_number;

namespace {

/// A name in a comment line must not end the line.
std::string one_line(std::string name) {
  for (char& c : name)
    if (c == '\n' || c == '\r') c = ' ';
  return name;
}

std::string node_file(const Mesh& mesh) {
  std::string out =
      "# tessera mesh, coordinates in um\n" + std::to_string(mesh.points.size()) + " 3 0 0\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    out += std::to_string(v + 1);
    for (double x : mesh.points[v]) {
      out += ' ';
      append_number(out, x);
    }
    out += '\n';
  }
  return out;
}

std::string ele_file(const Mesh& mesh) {
  std::string out;
  for (std::size_t r = 0; r < mesh.regions.size(); ++r)
    out += "# region " + std::to_string(r + 1) + ": " + one_line(mesh.regions[r].name) + "\n";
  out += std::to_string(mesh.tets.size()) + " 4 1\n";
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    out += std::to_string(t + 1);
    for (int v : mesh.tets[t]) out += ' ' + std::to_string(v + 1);
    out += ' ' + std::to_string(mesh.tet_region[t] + 1) + '\n';
  }
  return out;
}

std::string face_file(const Mesh& mesh) {
  const std::vector<Tri> boundary = io_detail::region_boundary_faces(mesh);
  std::vector<std::vector<char>> in(mesh.contacts.size(), std::vector<char>(mesh.points.size(), 0));
  for (std::size_t c = 0; c < mesh.contacts.size(); ++c)
    for (int v : mesh.contacts[c].nodes) in[c][v] = 1;
  std::string header, body;
  for (std::size_t c = 0; c < mesh.contacts.size(); ++c)
    header += "# contact " + std::to_string(c + 1) + ": " + one_line(mesh.contacts[c].name) + "\n";
  std::size_t n = 0;
  auto add = [&](const Tri& f, std::size_t marker) {
    body += std::to_string(++n) + ' ' + std::to_string(f[0] + 1) + ' ' + std::to_string(f[1] + 1) +
            ' ' + std::to_string(f[2] + 1) + ' ' + std::to_string(marker) + '\n';
  };
  // A face in two contacts is listed once for each.
  for (const Tri& f : boundary) {
    bool any = false;
    for (std::size_t c = 0; c < mesh.contacts.size(); ++c)
      if (in[c][f[0]] && in[c][f[1]] && in[c][f[2]]) {
        add(f, c + 1);
        any = true;
      }
    if (!any) add(f, 0);
  }
  return header + std::to_string(n) + " 1\n" + body;
}

}  // namespace

void write_tetgen(const std::filesystem::path& base, const Mesh& mesh) {
  const std::string b = base.string();
  write_file_atomically(b + ".node", node_file(mesh));
  write_file_atomically(b + ".ele", ele_file(mesh));
  write_file_atomically(b + ".face", face_file(mesh));
}

}  // namespace tessera

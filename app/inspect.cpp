// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera inspect MESHFILE`: the admissibility report of any mesh, ours or
// another tool's. Checks that need the structure's PLC are "n/a".
#include <chrono>
#include <cstdio>
#include <optional>

#include "app/commands.hpp"
#include "app/pipeline.hpp"
#include "io/mesh_files.hpp"

namespace tessera::app {

namespace {

void print_count(const char* name, const std::optional<long>& count) {
  if (count)
    std::printf("  %-34s %ld\n", name, *count);
  else
    std::printf("  %-34s n/a (needs the structure's PLC)\n", name);
}

/// Whether the tetrahedra form a mesh at all: any mesh, no PLC needed.
void print_topology(const MeshTopology& t) {
  print_count("coincident_nodes", t.coincident_nodes);
  print_count("flat_tetrahedra", t.flat_tetrahedra);
  print_count("inverted_tetrahedra", t.inverted_tetrahedra);
  print_count("non_manifold_faces", t.non_manifold_faces);
  print_count("folded_faces", t.folded_faces);
  print_count("non_manifold_boundary_edges", t.non_manifold_boundary_edges);
  print_count("overlapping_edges", t.overlapping_edges);
  print_count("internal_boundary_faces", t.internal_boundary_faces);
  print_count("volume_mismatch", t.volume_mismatch);
}

void print_report(const std::string& file, const Mesh& mesh, const MeshReport& report) {
  std::printf("%s: %ld nodes, %ld tetrahedra, %ld boundary triangles\n", file.c_str(), report.nodes,
              report.tetrahedra, report.boundary_triangles);
  std::printf("regions:\n");
  for (const RegionStats& r : report.regions)
    std::printf("  %-24s %8ld nodes %9ld tetrahedra %12.6g um^3\n", r.name.c_str(), r.nodes,
                r.tetrahedra, r.volume_um3);
  if (!mesh.contacts.empty()) std::printf("contacts:\n");
  for (const MeshContact& c : mesh.contacts)
    std::printf("  %-24s %8zu nodes\n", c.name.c_str(), c.nodes.size());
  const MeshQuality& q = report.quality;
  std::printf("checks:\n");
  for (const GuaranteeCount& g : guarantee_counts(q)) print_count(g.name, g.count);
  print_topology(q.topology);
  std::printf("  %-34s %.4g\n", "min_dihedral_deg", q.min_dihedral_deg);
  std::printf("  %-34s %.4g\n", "max_radius_edge_ratio", q.max_radius_edge_ratio);
  std::printf("violations: %ld\n", q.violations());
  if (!q.topology.first_problems.empty())
    std::printf(
        "not a valid mesh (the first offending object of each check; indices 0-based, "
        "nodes numbered as read, unused ones dropped):\n");
  for (const std::string& problem : q.topology.first_problems)
    std::printf("  %s\n", problem.c_str());
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int inspect_command(const InspectArgs& args) {
  auto t0 = std::chrono::steady_clock::now();
  MeshedDevice inspected;
  inspected.mesh = read_mesh_file(args.mesh_file, args.scale);
  const double t_read = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const MeshQuality quality = verify_mesh(inspected.mesh, &inspected.flags);
  inspected.report = make_mesh_report(inspected.mesh, quality);
  inspected.report.timings_s["read_mesh"] = t_read;
  inspected.report.timings_s["verify"] = seconds_since(t0);
  print_report(args.mesh_file, inspected.mesh, inspected.report);
  if (!args.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.out_dir, ec);
    if (ec) throw IoError(args.out_dir + ": cannot create the output directory: " + ec.message());
    write_mesh_outputs(args.out_dir, inspected);
  }
  std::fflush(stdout);
  return quality.violations() > 0 ? kViolations : kDone;
}

}  // namespace tessera::app

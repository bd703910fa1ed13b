// SPDX-License-Identifier: GPL-3.0-or-later
// delaunay_floor POINTS [--repeat N]: times CGAL's Delaunay_triangulation_3
// (exact predicates, inexact constructions) on a point set, built by one
// range insertion (spatially sorted), best of N runs (default 3). POINTS is
// a TetGen .node file or plain text with "x y z" per line ('#' comments).
// Prints one line: points=... cells=... seconds=... (finite cells).
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel>;
using Point = Kernel::Point_3;

/// The next line that is not blank or a comment, comments stripped.
bool next_data_line(std::istream& in, std::string& line) {
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "delaunay_floor: %s\n", message.c_str());
  std::exit(2);
}

/// TetGen .node: "N 3 n_attributes markers", then "index x y z ...".
std::vector<Point> read_node_file(std::istream& in, const std::string& path) {
  std::string line;
  if (!next_data_line(in, line)) fail(path + ": empty .node file");
  long n = 0;
  int dim = 0;
  std::istringstream(line) >> n >> dim;
  if (n <= 0 || dim != 3) fail(path + ": the header must be 'N 3 ...' with N > 0");
  std::vector<Point> points;
  points.reserve(n);
  while (static_cast<long>(points.size()) < n && next_data_line(in, line)) {
    std::istringstream fields(line);
    long index;
    double x, y, z;
    if (!(fields >> index >> x >> y >> z)) fail(path + ": bad node line '" + line + "'");
    points.emplace_back(x, y, z);
  }
  if (static_cast<long>(points.size()) != n)
    fail(path + ": " + std::to_string(points.size()) + " nodes of " + std::to_string(n));
  return points;
}

std::vector<Point> read_xyz_file(std::istream& in, const std::string& path) {
  std::vector<Point> points;
  std::string line;
  while (next_data_line(in, line)) {
    std::istringstream fields(line);
    double x, y, z;
    if (!(fields >> x >> y >> z)) fail(path + ": bad point line '" + line + "'");
    points.emplace_back(x, y, z);
  }
  return points;
}

std::vector<Point> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open");
  const bool node = path.size() > 5 && path.compare(path.size() - 5, 5, ".node") == 0;
  return node ? read_node_file(in, path) : read_xyz_file(in, path);
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (path.empty() && arg[0] != '-')
      path = arg;
    else
      fail("usage: delaunay_floor POINTS(.node|.xyz) [--repeat N]");
  }
  if (path.empty()) fail("usage: delaunay_floor POINTS(.node|.xyz) [--repeat N]");
  const std::vector<Point> points = read_points(path);
  double best = std::numeric_limits<double>::infinity();
  std::size_t cells = 0, vertices = 0;
  for (int run = 0; run < repeat; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    Delaunay dt(points.begin(), points.end());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
    cells = dt.number_of_finite_cells();
    vertices = dt.number_of_vertices();
  }
  std::printf("points=%zu vertices=%zu cells=%zu seconds=%.6f runs=%d\n", points.size(), vertices,
              cells, best, repeat);
  return 0;
}

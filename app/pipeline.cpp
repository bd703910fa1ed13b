// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/pipeline.hpp"
#include "io/paths.hpp"
#include "io/writers.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const char* stage_name(MeshType type) {
  switch (type) {
    case MeshType::boundary_first:
      return "mesh";
    case MeshType::file:
      return "read_mesh";
    default:
      return "tensor_mesh";
  }
}

/// What `tessera run` writes beside the mesh outputs.
bool is_run_result(const fs::path& p) {
  const std::string name = p.filename().string();
  return p.extension() == ".csv" || name == "run_report.json" || name == "results.h5" ||
         name == "fields" || name == "state" || name == "journal" || name == "run.log";
}

bool is_result(const fs::path& p) {
  const std::string name = p.filename().string();
  return is_run_result(p) || name == "mesh_report.json" || name == "mesh.vtu";
}

/// "5 missing_boundary_faces, 661 circumcenters_outside_region, ...": the
/// nonzero checks.
std::string violation_counts(const MeshQuality& q) {
  auto checks = guarantee_counts(q);
  checks.push_back({"topology violations", q.topology.violations()});
  std::string out;
  for (const GuaranteeCount& g : checks)
    if (g.count.value_or(0) > 0)
      out += (out.empty() ? "" : ", ") + std::to_string(*g.count) + " " + g.name;
  return out;
}

/// A mesh tessera built must be well fitted for the box method to hold
/// (docs/design.md, "The guarantees"); a file mesh is only refused for its
/// topology (read_deck_mesh).
void refuse_ill_fitted(const Deck& deck, const MeshQuality& q) {
  if (deck.mesh.type == MeshType::file || q.violations() == 0) return;
  const std::string what =
      deck.path + ": the " +
      (deck.mesh.type == MeshType::boundary_first ? "boundary-first" : "tensor") +
      " mesh is not well fitted (" + violation_counts(q) + ")";
  if (deck.mesh.allow_violations) {
    std::fprintf(stderr, "warning: %s; used as mesh.allow_violations says\n", what.c_str());
    return;
  }
  throw MeshError(what +
                  ": its box-method equations would have negative couplings or control volumes "
                  "that leak across interfaces; `tessera mesh` writes mesh_report.json with every "
                  "violation's place and check; set [mesh] allow_violations = true to run on it "
                  "anyway");
}

}  // namespace

Deck load_deck_for(const std::string& path, const std::vector<std::string>& sets, bool strict) {
  Deck deck = load_deck(path, sets);
  if (strict && !deck.warnings.empty()) {
    std::vector<std::string> problems = deck.warnings;
    problems.push_back("(--strict refuses a deck with warnings)");
    throw DeckError(problems);
  }
  for (const std::string& w : deck.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  return deck;
}

void check_mesh_size(const Deck& deck) {
  const double limit = deck.mesh.max_nodes > 0 ? deck.mesh.max_nodes : default_max_nodes();
  const double estimate = estimate_nodes(deck.device, deck.mesh);
  if (estimate <= limit) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "%s: [mesh]: its sizes make about %.3g nodes (estimated from the size limits, "
                "gradings and layers), more than mesh.max_nodes = %.3g%s; coarsen the sizes, or "
                "raise mesh.max_nodes deliberately",
                deck.path.c_str(), estimate, limit,
                deck.mesh.max_nodes > 0 ? "" : " (the default for this machine's memory)");
  throw InputError(text);
}

namespace {

/// The mesher's counts per stage go to stderr when TESSERA_MESH_DEBUG is
/// set (docs/design.md, "Commands"): the switch is read here, not in the
/// mesher.
CellOptions with_debug_log(CellOptions options) {
  if (std::getenv("TESSERA_MESH_DEBUG"))
    options.debug_log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  return options;
}

}  // namespace

MeshedDevice mesh_device(const Deck& deck, bool for_solving) {
  check_mesh_size(deck);
  MeshedDevice out;
  auto t0 = std::chrono::steady_clock::now();
  BoundaryFirstLog log;
  if (deck.mesh.type == MeshType::boundary_first)
    out.mesh = build_boundary_first_mesh(deck.device, with_debug_log(deck.mesh.cells), &log);
  else if (deck.mesh.type == MeshType::file)
    out.mesh = read_deck_mesh(deck.device, deck.mesh);
  else
    out.mesh = build_tensor_mesh(deck.device, deck.mesh);
  double t_mesh = seconds_since(t0), t_verify = 0;
  MeshQuality quality;
  if (log.quality) {  // the boundary-first mesher verified its own mesh
    quality = *log.quality;
    out.flags = std::move(log.flags);
    t_verify = log.timings["self_check"];
    t_mesh -= t_verify;
  } else {
    t0 = std::chrono::steady_clock::now();
    quality = verify_mesh(out.mesh, &out.flags);
    t_verify = seconds_since(t0);
  }
  out.report = make_mesh_report(out.mesh, quality, &out.flags);
  out.report.timings_s = log.timings;
  out.report.timings_s.erase("self_check");  // reported as "verify", below
  if (deck.mesh.type == MeshType::boundary_first) {
    out.report.layers = log.layers;
    out.report.repair_points = log.repair_points;
  }
  for (const LayerReport& l : log.layers) std::fprintf(stderr, "%s\n", describe_layers(l).c_str());
  out.report.timings_s[stage_name(deck.mesh.type)] = t_mesh;
  out.report.timings_s["verify"] = t_verify;
  std::fprintf(stderr, "mesh: %ld nodes, %ld tetrahedra, %ld violations (%.2f s + %.2f s verify)\n",
               out.report.nodes, out.report.tetrahedra, quality.violations(), t_mesh, t_verify);
  if (quality.violations() > 0)
    std::fprintf(stderr, "mesh: not well fitted:\n%s\n",
                 describe_violations(quality, out.report.violation_sites).c_str());
  if (for_solving) refuse_ill_fitted(deck, quality);
  return out;
}

void write_mesh_outputs(const fs::path& dir, const MeshedDevice& meshed) {
  write_file_atomically(path_under(dir, "mesh_report.json"),
                        mesh_report_json(meshed.report) + "\n");
  write_vtu(path_under(dir, "mesh.vtu"), meshed.mesh, NodeFields{}, &meshed.flags);
}

bool holds_run_results(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (is_run_result(entry.path())) return true;
  return false;
}

OutputLock::OutputLock(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir.string() + ": cannot create the output directory: " + ec.message());
  // Like every output, the lock stays under -o: path_under refuses a
  // symbolic link that leads out, O_NOFOLLOW one planted after the check.
  const fs::path path = path_under(dir, ".lock");
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw IoError(path.string() + ": cannot open the lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {0};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string owner = n > 0 ? std::string(pid, static_cast<size_t>(n)) : "unknown";
    throw InputError(dir.string() + ": in use by another tessera process (pid " +
                     owner.substr(0, owner.find('\n')) +
                     "); wait for it to finish or choose another output directory");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the pid; only the message of a rival would lack it.
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

void prepare_output_dir(const fs::path& dir, bool overwrite, bool resume) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir.string() + ": cannot create the output directory: " + ec.message());
  std::vector<fs::path> results;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    // The caller holds the folder's lock, so a temporary left by
    // write_file_atomically is an orphan of a process that was killed.
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove(entry.path(), ec);
    else if (entry.path().parent_path() == dir && is_result(entry.path()))
      results.push_back(entry.path());
  }
  if (results.empty() || resume) return;
  if (!overwrite)
    throw InputError(dir.string() + ": already holds results (e.g. " +
                     results.front().filename().string() +
                     "); pass --overwrite to replace them or --resume to continue");
  for (const fs::path& p : results) fs::remove_all(p);
}

}  // namespace tessera::app

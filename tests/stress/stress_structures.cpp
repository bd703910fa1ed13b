// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher's stress run (scripts/stress): every structure family of
// tests/common/structures.hpp over a range of seeds, each case meshed in a
// child process so that a crash or a hang (past --timeout seconds) is
// recorded as such and the run goes on. Prints a line per case as it ends,
// then per family the share with all six checks zero and the worst cases.
// With --out DIR, appends each case to DIR/stress.csv (flushed) and writes
// each case that is not well fitted as a deck DIR/failures/FAMILY_SEED.toml,
// which `tessera mesh` replays.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/structures.hpp"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

struct Args {
  std::vector<std::string> families;
  unsigned first = 1, count = 40;
  double timeout = 60;
  std::string out;
};

struct Outcome {
  std::string family;
  unsigned seed = 0;
  std::string status;  // "clean", "violations", "error", "crash", "timeout"
  long violations = 0, nodes = 0;
  double seconds = 0, volume_error = 0;
  std::string detail;  // the counts, or the error
  std::string what;
};

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, c);)
    if (!part.empty()) out.push_back(part);
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
      return argv[++i];
    };
    if (k == "--family")
      a.families = split(value(), ',');
    else if (k == "--first")
      a.first = static_cast<unsigned>(std::stoul(value()));
    else if (k == "--count")
      a.count = static_cast<unsigned>(std::stoul(value()));
    else if (k == "--timeout")
      a.timeout = std::stod(value());
    else if (k == "--out")
      a.out = value();
    else
      throw std::invalid_argument("unknown argument " + k +
                                  " (--family A,B --first S --count N --timeout S --out DIR)");
  }
  if (a.families.empty()) a.families = test::structure_families();
  return a;
}

std::string counts(const test::StructureResult& r) {
  const MeshQuality& q = r.quality;
  char b[240];
  std::snprintf(b, sizeof b,
                "missing %ld, non-Delaunay %ld, centres out %ld, face centres out %ld, "
                "negative %ld, isolated %ld, topology %ld, volume error %.1e",
                q.missing_boundary_faces.value_or(-1), q.non_delaunay_faces,
                q.circumcenters_outside_region, q.face_circumcenters_outside_region,
                q.negative_couplings, q.isolated_boundary_nodes.value_or(-1),
                q.topology.violations(), r.worst_volume_error);
  std::string s = b;
  for (const LayerReport& l : r.layers)
    s += "; layers " + l.interface + " " + std::to_string(l.triangles_stacked) + "/" +
         std::to_string(l.triangles) + " stacked";
  return s;
}

/// In the child: meshes the case and writes one line to `fd`.
[[noreturn]] void run_child(const test::Structure& s, int fd) {
  std::string line;
  try {
    const test::StructureResult r = test::mesh_structure(s);
    char head[160];
    std::snprintf(head, sizeof head, "%s\t%ld\t%ld\t%.3f\t%.3e\t",
                  r.well_fitted() ? "clean" : "violations", r.quality.violations(), r.nodes,
                  r.seconds, r.worst_volume_error);
    line = head + counts(r);
  } catch (const std::exception& e) {
    line = std::string("error\t0\t0\t0\t0\t") + e.what();
  }
  std::replace(line.begin(), line.end(), '\n', ' ');
  line += "\n";
  if (::write(fd, line.data(), line.size()) < 0) _exit(3);
  _exit(0);
}

Outcome run_case(const test::Structure& s, double timeout) {
  Outcome o{s.family, s.seed, "crash", 0, 0, 0, 0, "", s.what};
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) throw std::runtime_error("pipe failed");
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipe_fd[0]);
    run_child(s, pipe_fd[1]);
  }
  ::close(pipe_fd[1]);
  const auto t0 = std::chrono::steady_clock::now();
  std::string text;
  char buf[4096];
  for (;;) {
    const double left =
        timeout - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      o.status = "timeout";
      break;
    }
    pollfd p{pipe_fd[0], POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::min(left, 1.0) * 1000) + 1) <= 0) continue;
    const ssize_t n = ::read(pipe_fd[0], buf, sizeof buf);
    if (n <= 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.status == "timeout") return o;
  const std::vector<std::string> f = split(text.substr(0, text.find('\n')), '\t');
  if (f.size() < 6) {
    o.detail =
        WIFSIGNALED(status) ? std::string("signal ") + strsignal(WTERMSIG(status)) : "no result";
    return o;
  }
  o.status = f[0];
  o.violations = std::stol(f[1]);
  o.nodes = std::stol(f[2]);
  o.seconds = std::stod(f[3]);
  o.volume_error = std::stod(f[4]);
  o.detail = f[5];
  return o;
}

void keep(const Args& a, const test::Structure& s, const Outcome& o) {
  if (a.out.empty()) return;
  std::ofstream csv(fs::path(a.out) / "stress.csv", std::ios::app);
  csv << o.family << ',' << o.seed << ',' << o.status << ',' << o.violations << ',' << o.nodes
      << ',' << o.seconds << ',' << o.volume_error << ",\"" << o.what << "\",\"" << o.detail
      << "\"\n";
  csv.flush();
  if (o.status == "clean") return;
  const fs::path dir = fs::path(a.out) / "failures";
  fs::create_directories(dir);
  const fs::path deck = dir / (o.family + "_" + std::to_string(o.seed) + ".toml");
  std::ofstream(deck) << test::structure_deck(s) << "# " << o.status << ": " << o.detail << "\n";
}

void summarize(const std::vector<Outcome>& all) {
  std::map<std::string, std::vector<const Outcome*>> by_family;
  for (const Outcome& o : all) by_family[o.family].push_back(&o);
  std::printf("\n%-20s %9s %8s %8s %s\n", "family", "clean", "share", "slowest", "worst cases");
  long clean_all = 0;
  for (const std::string& name : tessera::test::structure_families()) {
    const auto it = by_family.find(name);
    if (it == by_family.end()) continue;
    std::vector<const Outcome*> v = it->second;
    const long clean =
        std::count_if(v.begin(), v.end(), [](auto* o) { return o->status == "clean"; });
    clean_all += clean;
    double slowest = 0;
    for (auto* o : v) slowest = std::max(slowest, o->seconds);
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) {
      return (a->status != "violations") > (b->status != "violations") ||
             ((a->status != "violations") == (b->status != "violations") &&
              a->violations > b->violations);
    });
    std::string worst;
    for (size_t k = 0; k < std::min<size_t>(3, v.size()); ++k)
      if (v[k]->status != "clean")
        worst +=
            (worst.empty() ? "" : ", ") + std::string("seed ") + std::to_string(v[k]->seed) + " (" +
            (v[k]->status == "violations" ? std::to_string(v[k]->violations) : v[k]->status) + ")";
    std::printf("%-20s %4ld/%-4zu %7.1f%% %7.1fs %s\n", name.c_str(), clean, v.size(),
                100.0 * clean / v.size(), slowest, worst.c_str());
  }
  std::printf("%-20s %4ld/%-4zu %7.1f%%\n", "all", clean_all, all.size(),
              100.0 * clean_all / std::max<size_t>(1, all.size()));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    if (!a.out.empty()) fs::create_directories(a.out);
    std::vector<Outcome> all;
    for (unsigned seed = a.first; seed < a.first + a.count; ++seed)
      for (const std::string& family : a.families) {
        const test::Structure s = test::make_structure(family, seed);
        const Outcome o = run_case(s, a.timeout);
        std::printf("%-20s seed %4u %-10s %6ld nodes %6.1fs  %s | %s\n", family.c_str(), seed,
                    o.status.c_str(), o.nodes, o.seconds, s.what.c_str(), o.detail.c_str());
        std::fflush(stdout);
        keep(a, s, o);
        all.push_back(o);
      }
    summarize(all);
    return std::all_of(all.begin(), all.end(), [](const Outcome& o) { return o.status == "clean"; })
               ? 0
               : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tessera_stress: %s\n", e.what());
    return 2;
  }
}

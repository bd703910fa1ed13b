// SPDX-License-Identifier: GPL-3.0-or-later
// The resume state: text header lines, then the sweep cursor's vectors as
// raw doubles. Version 2 carries the whole cursor (the predictor's history
// and the row start of nested sweeps), the rows committed per sweep and a
// fingerprint of the mesh; version 3 adds where the LU carried across
// solves and its analysis were taken (a version 2 file resumes without).
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/run_state.hpp"
#include "io/writers.hpp"

namespace tessera {

namespace {

constexpr const char* kMagic = "tessera-state 3";
constexpr const char* kMagicWithoutFactors = "tessera-state 2";

/// FNV-1a, 64 bit: stable across runs and builds, unlike std::hash.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= bytes[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  return fnv1a(s.data(), s.size(), h);
}

template <class T>
std::uint64_t fnv1a_vector(const std::vector<T>& v, std::uint64_t h) {
  h = fnv1a(std::to_string(v.size()), h);
  return v.empty() ? h : fnv1a(v.data(), v.size() * sizeof(T), h);
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void put_doubles(std::string& out, const std::vector<double>& v) {
  if (v.empty()) return;
  const auto* bytes = reinterpret_cast<const char*>(v.data());
  out.append(bytes, v.size() * sizeof(double));
}

}  // namespace

std::string deck_fingerprint(const std::string& deck_path,
                             const std::vector<std::string>& overrides) {
  std::ifstream in(deck_path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::uint64_t h = fnv1a(text.str());
  for (const std::string& o : overrides) h = fnv1a("\n--set " + o, h);
  return hex(h);
}

std::string mesh_fingerprint(const Mesh& mesh) {
  std::uint64_t h = fnv1a_vector(mesh.points, 1469598103934665603ull);
  h = fnv1a_vector(mesh.tets, h);
  h = fnv1a_vector(mesh.tet_region, h);
  for (const MeshRegion& r : mesh.regions) h = fnv1a(r.name + "\n" + r.material + "\n", h);
  for (const MeshContact& c : mesh.contacts) h = fnv1a_vector(c.nodes, fnv1a(c.name + "\n", h));
  return hex(h);
}

void write_resume_state(const std::filesystem::path& path, const ResumeState& s) {
  const SweepCursor& c = s.cursor;
  std::ostringstream head;
  head << kMagic << "\n" << s.fingerprint << "\n" << s.mesh_hash << "\n";
  head << s.sweep << " " << (s.finished ? 1 : 0) << " " << s.rows.size();
  for (long r : s.rows) head << " " << r;
  head << "\n"
       << c.next_point << " " << c.failed_row << " " << c.points_failed << " " << c.voltages.size()
       << " " << c.row_start_voltages.size() << " " << c.row_start_state.size() << " "
       << c.history.size();
  for (const SweepAnchor& a : c.history) head << " " << a.x.size();
  head << "\n"
       << c.analysed_voltages.size() << " " << c.analysed_state.size() << " "
       << c.factored_voltages.size() << " " << c.factored_state.size() << "\n";
  std::string out = head.str();
  put_doubles(out, c.voltages);
  put_doubles(out, c.row_start_voltages);
  put_doubles(out, c.row_start_state);
  for (const SweepAnchor& a : c.history) {
    put_doubles(out, {a.v});
    put_doubles(out, a.x);
  }
  put_doubles(out, c.analysed_voltages);
  put_doubles(out, c.analysed_state);
  put_doubles(out, c.factored_voltages);
  put_doubles(out, c.factored_state);
  write_file_atomically(path, out);
}

namespace {

class StateReader {
 public:
  explicit StateReader(const std::filesystem::path& path)
      : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw IoError(path.string() + ": no saved state to resume from");
  }
  IoError damaged(const std::string& why) const {
    return IoError(path_.string() + ": damaged resume state (" + why + "); rerun with --overwrite");
  }
  std::string line() {
    std::string l;
    if (!std::getline(in_, l)) throw damaged("truncated header");
    return l;
  }
  std::vector<double> doubles(std::size_t n) {
    std::vector<double> v(n);
    in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
    if (!in_) throw damaged("truncated");
    return v;
  }
  bool at_end() { return in_.peek() == std::char_traits<char>::eof(); }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
};

/// A count from the header, refused when it is negative or absurd, so a
/// damaged file cannot ask for an enormous allocation.
std::size_t count_from(std::istringstream& in, const StateReader& reader) {
  long long n = -1;
  if (!(in >> n) || n < 0 || n > (1ll << 34)) throw reader.damaged("bad count");
  return static_cast<std::size_t>(n);
}

}  // namespace

ResumeState read_resume_state(const std::filesystem::path& path) {
  StateReader reader(path);
  const std::string magic = reader.line();
  const bool with_factors = magic == kMagic;
  if (magic.rfind("tessera-state ", 0) == 0 && !with_factors && magic != kMagicWithoutFactors)
    throw IoError(path.string() + ": saved by another version of tessera ('" + magic +
                  "'); rerun with --overwrite");
  if (!with_factors && magic != kMagicWithoutFactors)
    throw reader.damaged("not a tessera state file");
  ResumeState s;
  s.fingerprint = reader.line();
  s.mesh_hash = reader.line();
  std::istringstream progress(reader.line());
  int finished = 0;
  if (!(progress >> s.sweep >> finished) || s.sweep < 0) throw reader.damaged("bad header");
  s.finished = finished != 0;
  s.rows.resize(count_from(progress, reader));
  for (long& r : s.rows)
    if (!(progress >> r) || r < 0) throw reader.damaged("bad row count");
  std::istringstream cursor(reader.line());
  SweepCursor& c = s.cursor;
  if (!(cursor >> c.next_point >> c.failed_row >> c.points_failed))
    throw reader.damaged("bad cursor");
  const std::size_t n_voltages = count_from(cursor, reader);
  const std::size_t n_row_voltages = count_from(cursor, reader);
  const std::size_t n_row_state = count_from(cursor, reader);
  std::vector<std::size_t> anchor_sizes(count_from(cursor, reader));
  if (anchor_sizes.size() > 2) throw reader.damaged("bad history");
  for (std::size_t& n : anchor_sizes) n = count_from(cursor, reader);
  std::size_t n_analysed_voltages = 0, n_analysed_state = 0;
  std::size_t n_factored_voltages = 0, n_factored_state = 0;
  if (with_factors) {
    std::istringstream factored(reader.line());
    n_analysed_voltages = count_from(factored, reader);
    n_analysed_state = count_from(factored, reader);
    n_factored_voltages = count_from(factored, reader);
    n_factored_state = count_from(factored, reader);
  }
  c.voltages = reader.doubles(n_voltages);
  c.row_start_voltages = reader.doubles(n_row_voltages);
  c.row_start_state = reader.doubles(n_row_state);
  for (std::size_t n : anchor_sizes) {
    const double v = reader.doubles(1)[0];
    c.history.push_back({v, reader.doubles(n)});
  }
  c.analysed_voltages = reader.doubles(n_analysed_voltages);
  c.analysed_state = reader.doubles(n_analysed_state);
  c.factored_voltages = reader.doubles(n_factored_voltages);
  c.factored_state = reader.doubles(n_factored_state);
  if (!reader.at_end()) throw reader.damaged("trailing bytes");
  return s;
}

CurveTable read_curve_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path.string() + ": cannot read the curve");
  CurveTable t;
  std::string line;
  if (std::getline(in, line)) {
    std::istringstream h(line);
    std::string cell;
    while (std::getline(h, cell, ',')) t.columns.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(r, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() == t.columns.size()) t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace tessera

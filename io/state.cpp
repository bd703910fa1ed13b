// SPDX-License-Identifier: GPL-3.0-or-later
// The resume state: a text header, then the state as raw doubles.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/io.hpp"

namespace tessera {

namespace {

constexpr const char* kMagic = "tessera-state 1";

/// FNV-1a, 64 bit: stable across runs and builds, unlike std::hash.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string bytes_of(const std::vector<double>& v) {
  std::string out(v.size() * sizeof(double), '\0');
  if (!v.empty()) std::memcpy(out.data(), v.data(), out.size());
  return out;
}

}  // namespace

std::string deck_fingerprint(const std::string& deck_path,
                             const std::vector<std::string>& overrides) {
  std::ifstream in(deck_path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::uint64_t h = fnv1a(text.str());
  for (const std::string& o : overrides) h = fnv1a("\n--set " + o, h);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void write_resume_state(const std::filesystem::path& path, const ResumeState& s) {
  std::ostringstream out;
  out << kMagic << "\n"
      << s.fingerprint << "\n"
      << s.sweep << " " << s.next_point << " " << s.voltages.size() << " " << s.state.size()
      << "\n";
  write_file_atomically(path, out.str() + bytes_of(s.voltages) + bytes_of(s.state));
}

ResumeState read_resume_state(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": no saved state to resume from");
  auto damaged = [&](const std::string& why) {
    return IoError(path.string() + ": damaged resume state (" + why + ")");
  };
  std::string magic;
  std::getline(in, magic);
  if (magic != kMagic) throw damaged("not a tessera state file");
  ResumeState s;
  std::getline(in, s.fingerprint);
  size_t nv = 0, ns = 0;
  std::string counts;
  std::getline(in, counts);
  std::istringstream c(counts);
  if (!(c >> s.sweep >> s.next_point >> nv >> ns)) throw damaged("bad header");
  s.voltages.resize(nv);
  s.state.resize(ns);
  in.read(reinterpret_cast<char*>(s.voltages.data()),
          static_cast<std::streamsize>(nv * sizeof(double)));
  in.read(reinterpret_cast<char*>(s.state.data()),
          static_cast<std::streamsize>(ns * sizeof(double)));
  if (!in) throw damaged("truncated");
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

// SPDX-License-Identifier: GPL-3.0-or-later
// Names that become file names, and output paths that must stay under -o.
#include <algorithm>
#include <cctype>

#include "io/paths.hpp"

namespace tessera {

namespace fs = std::filesystem;

namespace {

bool safe_character(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || c == '_' || c == '-' || c == '.' || c == '+';
}

/// Whether `inner` lies strictly below `outer` (both absolute, normal).
bool lies_under(const fs::path& inner, const fs::path& outer) {
  const fs::path rel = inner.lexically_relative(outer);
  return !rel.empty() && rel != "." && *rel.begin() != "..";
}

fs::path absolute_normal(const fs::path& p) {
  return fs::absolute(p).lexically_normal();
}

}  // namespace

bool is_safe_file_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxFileNameLength) return false;
  if (name.front() == '.' || name.front() == '-') return false;
  return std::all_of(name.begin(), name.end(), safe_character);
}

std::string safe_file_name_rule() {
  return "1 to " + std::to_string(kMaxFileNameLength) +
         " of the characters A-Z a-z 0-9 _ - . +, not starting with '.' or '-'";
}

fs::path path_under(const fs::path& dir, const fs::path& relative) {
  const fs::path target = absolute_normal(dir / relative);
  const fs::path root = absolute_normal(dir);
  auto refuse = [&](const std::string& why) {
    return IoError("refusing to write " + (dir / relative).string() + ": " + why +
                   " (every output stays under the output directory " + dir.string() + ")");
  };
  if (relative.is_absolute() || !lies_under(target, root))
    throw refuse("the path leaves the output directory");
  // A symbolic link inside the directory could still lead out of it.
  std::error_code ec;
  const fs::path real_parent = fs::weakly_canonical(target.parent_path(), ec);
  const fs::path real_root = fs::weakly_canonical(root, ec);
  if (!ec && real_parent != real_root && !lies_under(real_parent, real_root))
    throw refuse("a symbolic link leads out of the output directory");
  // Nor may the file itself be a link: appending to a CSV or cutting it
  // back on resume would write through it to wherever it points.
  if (fs::is_symlink(fs::symlink_status(target, ec)))
    throw refuse("it is a symbolic link (outputs are written in place, never through a link)");
  return dir / relative;
}

}  // namespace tessera

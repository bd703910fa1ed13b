// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Output paths: which names from a deck may become file names, and
// path_under, through which every file under an output folder is named.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "io/errors.hpp"

namespace tessera {

// ---- output paths --------------------------------------------------------

/// The longest name (a sweep's, a study variant's) that becomes a file name.
inline constexpr std::size_t kMaxFileNameLength = 64;

/// Whether a name from a deck may become part of a file name: see
/// safe_file_name_rule(). Such a name has no separator and no "..", so it
/// cannot lead out of the output directory.
bool is_safe_file_name(std::string_view name);
/// The rule of is_safe_file_name in words, for messages.
std::string safe_file_name_rule();

/// `dir / relative`, checked to lie under `dir` before anything opens it:
/// lexically (no absolute part, no ".." that climbs out), through
/// symbolic links of its parent folders, and not itself a symbolic link
/// (which an append would write through). Throws IoError otherwise. Every
/// file a command writes under its -o directory is named through this.
std::filesystem::path path_under(const std::filesystem::path& dir,
                                 const std::filesystem::path& relative);

}  // namespace tessera

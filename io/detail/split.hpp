// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Splitting text at a separator: a --set key at its dots, a CSV line at
// its commas (the curve CSVs tessera writes quote nothing).
#include <string>
#include <vector>

namespace tessera::io_detail {

/// The pieces of `text` between the `separator`s, empty ones included:
/// "a..b" at '.' gives "a", "", "b"; "" gives one empty piece.
inline std::vector<std::string> split_at(const std::string& text, char separator) {
  std::vector<std::string> pieces;
  std::size_t begin = 0;
  while (true) {
    const std::size_t at = text.find(separator, begin);
    pieces.push_back(text.substr(begin, at == std::string::npos ? at : at - begin));
    if (at == std::string::npos) return pieces;
    begin = at + 1;
  }
}

}  // namespace tessera::io_detail

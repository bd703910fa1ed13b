// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The errors of io/: a malformed deck and a file that cannot be read or
// written. Both are InputErrors (exit status 2).
#include <string>
#include <vector>

#include "device/errors.hpp"

namespace tessera {

/// A malformed deck. what() holds one line per problem, each
/// "DECK:LINE:COL: message" (or "--set KEY: message" for an override).
struct DeckError : InputError {
  explicit DeckError(std::vector<std::string> problems);
  std::vector<std::string> problems;
};

/// A file that cannot be read or written.
struct IoError : InputError {
  using InputError::InputError;
};

}  // namespace tessera

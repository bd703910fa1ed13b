// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Typed, always-on errors. Every error a user can cause derives from
// InputError; the command line maps it to exit status 2 and prints what().
#include <stdexcept>
#include <string>

namespace tessera {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A device description that cannot be built (degenerate box, unknown region, ...).
struct GeometryError : InputError {
  using InputError::InputError;
};

}  // namespace tessera

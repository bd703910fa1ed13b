// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Contracts: TESSERA_ASSERT(condition, message) states what must hold
// where a false condition is a programming error, never bad input (input
// errors are thrown as InputError: docs/design.md, "Errors"). It is
// checked in a build with contracts, a debug build (NDEBUG not defined) or
// one configured with -DTESSERA_CONTRACTS=ON, and ends the process with
// the condition, the message and the place; in any other build neither
// the condition nor the message is evaluated, so a check may be slow.
#include <string>

namespace tessera {

#if !defined(NDEBUG) || defined(TESSERA_CONTRACTS)
inline constexpr bool kContracts = true;
#else
inline constexpr bool kContracts = false;
#endif

/// Prints "contract failed" with the place and aborts.
[[noreturn]] void contract_failed(const char* condition, const std::string& message,
                                  const char* file, int line);

}  // namespace tessera

#define TESSERA_ASSERT(condition, message)                                                     \
  do {                                                                                         \
    if constexpr (::tessera::kContracts) {                                                     \
      if (!(condition)) ::tessera::contract_failed(#condition, (message), __FILE__, __LINE__); \
    }                                                                                          \
  } while (false)

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Time bounds in tests catch runaway work (a mesher that once took 60 s and
// left thousands of violations where it now takes one), not speed: speed
// is measured in bench/. Under AddressSanitizer (scripts/sanitize) the same
// code runs several times slower, so the bound is scaled there.

namespace tessera::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr double kSanitizerSlowdown = 10;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr double kSanitizerSlowdown = 10;
#else
inline constexpr double kSanitizerSlowdown = 1;
#endif
#else
inline constexpr double kSanitizerSlowdown = 1;
#endif

/// Without NDEBUG (scripts/test-debug: -O1, contracts and CGAL's own
/// assertions on) the mesher runs a few times slower still.
#if !defined(NDEBUG)
inline constexpr double kAssertionSlowdown = 5;
#else
inline constexpr double kAssertionSlowdown = 1;
#endif

/// `seconds` in this build: scaled by kSanitizerSlowdown and kAssertionSlowdown.
inline double time_limit(double seconds) {
  return seconds * kSanitizerSlowdown * kAssertionSlowdown;
}

}  // namespace tessera::test

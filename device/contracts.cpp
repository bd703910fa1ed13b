// SPDX-License-Identifier: GPL-3.0-or-later
#include "device/contracts.hpp"

#include <cstdio>
#include <cstdlib>

namespace tessera {

void contract_failed(const char* condition, const std::string& message, const char* file,
                     int line) {
  std::fprintf(stderr, "tessera: contract failed at %s:%d: %s: %s\n", file, line, condition,
               message.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace tessera

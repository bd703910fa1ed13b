// SPDX-License-Identifier: GPL-3.0-or-later
#include "device/build_info.hpp"

#include "tessera_commit.hpp"

namespace tessera {

const BuildInfo& build_info() {
  static const BuildInfo info{TESSERA_VERSION, TESSERA_COMMIT, TESSERA_BUILD_TYPE};
  return info;
}

}  // namespace tessera

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// JSON objects behind mesh_report.json and run_report.json. ordered_json
// keeps keys in the order written, so the files read top to bottom.
#include <nlohmann/json.hpp>

#include "mesher/mesher.hpp"

namespace tessera::detail {

inline constexpr int kReportFormatVersion = 1;

/// The mesh_report.json object (docs/design.md, "mesh_report.json").
nlohmann::ordered_json mesh_report_object(const MeshReport& report);

}  // namespace tessera::detail

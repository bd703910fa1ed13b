// SPDX-License-Identifier: GPL-3.0-or-later
// [mesh.adapt]: solution-adaptive refinement of the boundary-first cells
// (docs/deck.md; docs/design.md, "Solution-adaptive refinement").
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_sweeps.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kAdaptPoints{"ends", "all"};

/// `quantity = "all"` or a contact's name; false after a report.
bool read_quantity(TableReader& adapt, const DeviceSpec& device, AdaptOptions& out) {
  const std::optional<std::string> quantity = adapt.string("quantity");
  if (!quantity) return adapt.find("quantity") == nullptr;  // a wrong type is reported
  if (*quantity == "all") return true;
  if (!check_contact(adapt, adapt.describe("quantity") + " (\"all\" or a contact)", *quantity,
                     adapt.problems().locate(*adapt.find("quantity")), device))
    return false;
  out.quantity = *quantity;
  return true;
}

}  // namespace

std::optional<AdaptOptions> read_mesh_adapt(TableReader& root, const MesherOptions& mesh,
                                            const DeviceSpec& device) {
  const toml::table* mesh_table = root.table().get_as<toml::table>("mesh");
  if (mesh_table == nullptr) return std::nullopt;
  TableReader parent(root.values(), *mesh_table, root.child_name("mesh"));
  const toml::table* table = parent.subtable("adapt");
  if (table == nullptr) return std::nullopt;
  TableReader adapt(root.values(), *table, parent.child_name("adapt"));
  AdaptOptions out;
  adapt.number_into("accuracy", out.accuracy, Bound::positive);
  out.all_points = adapt.choice("points", kAdaptPoints, 0).value_or(0) == 1;
  adapt.number_into("node_budget", out.node_budget, Bound::positive);
  if (const std::optional<int> rounds = adapt.integer_in("max_rounds", 1, 50))
    out.max_rounds = *rounds;
  adapt.number_into("threshold", out.threshold, Bound::positive);
  adapt.number_into("fraction", out.fraction, Bound::non_negative);
  if (out.fraction > 1) {
    adapt.problems().add(
        *adapt.find("fraction"),
        adapt.describe("fraction") + " must be at most 1 (of the largest indicator)");
  }
  const bool quantity_ok = read_quantity(adapt, device, out);
  adapt.report_key_problems();
  // The loop turns flagged edges into the boundary-first mesher's
  // refinement boxes; the other meshers have none.
  if (mesh.type != MeshType::boundary_first) {
    adapt.problems().add(*table, parent.child_name("adapt") +
                                     " refines the boundary-first mesher's cells: it needs "
                                     "[mesh] type = \"boundary_first\"");
    return std::nullopt;
  }
  if (!quantity_ok) return std::nullopt;
  return out;
}

}  // namespace tessera::io_detail

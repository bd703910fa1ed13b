// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The columns of an I-V curve, shared by the CSV and HDF5 writers so the two
// files always agree: V(<contact>)... in V, I(<contact>)... in A, then
// newton_iterations.
#include <string>
#include <vector>

#include "solver/solver.hpp"

namespace tessera::detail {

std::vector<std::string> curve_columns(const std::vector<std::string>& contacts);

/// One row in curve_columns() order. Throws std::invalid_argument if the
/// point does not hold one voltage and one current per contact.
std::vector<double> curve_row(const BiasPoint& point, std::size_t n_contacts);

/// A number as written to text outputs: %.12g.
std::string format_number(double value);

}  // namespace tessera::detail

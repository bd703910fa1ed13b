// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera::io_detail {

namespace {

constexpr std::array<const char*, 3> kAxisNames{"x", "y", "z"};

bool extent_is_valid(double lo, double hi, BoxShape shape) {
  return shape == BoxShape::solid ? hi > lo : hi >= lo;
}

}  // namespace

std::optional<Box> read_box(TableReader& owner, const std::string& key, BoxShape shape,
                            bool required) {
  const toml::table* table = required ? owner.required_subtable(key) : owner.subtable(key);
  if (table == nullptr) return std::nullopt;
  TableReader reader(owner.values(), *table, owner.describe(key));
  Box box;
  bool complete = true;
  for (int axis = 0; axis < 3; ++axis) {
    const toml::node* node = reader.require(kAxisNames[axis]);
    std::optional<std::array<double, 2>> extent;
    if (node != nullptr) extent = owner.values().pair(*node, reader.describe(kAxisNames[axis]));
    if (!extent) {
      complete = false;
      continue;
    }
    const auto [lo, hi] = *extent;
    if (!extent_is_valid(lo, hi, shape)) {
      const char* rule = shape == BoxShape::solid ? "hi > lo" : "hi >= lo";
      owner.problems().add(*node, reader.describe(kAxisNames[axis]) + " must have " + rule +
                                      ", got [" + format_number(lo) + ", " + format_number(hi) +
                                      "]");
      complete = false;
      continue;
    }
    box.lo[axis] = lo;
    box.hi[axis] = hi;
  }
  reader.report_key_problems();
  if (!complete) return std::nullopt;
  return box;
}

std::string describe_box(const Box& box) {
  std::string text;
  for (int axis = 0; axis < 3; ++axis) {
    if (axis > 0) text += ", ";
    text += std::string(kAxisNames[axis]) + " = [" + format_number(box.lo[axis]) + ", " +
            format_number(box.hi[axis]) + "]";
  }
  return text;
}

}  // namespace tessera::io_detail

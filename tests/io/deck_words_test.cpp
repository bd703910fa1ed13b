// SPDX-License-Identifier: GPL-3.0-or-later
// The words of the deck's enumerated keys (io/detail/deck_words.hpp): the
// reader and the reports share one table per key, and docs/deck.md names
// every word of each.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "io/detail/deck_words.hpp"

namespace tessera::io_detail {
namespace {

std::string deck_doc() {
  std::ifstream in(std::string(TESSERA_SOURCE_DIR) + "/docs/deck.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Each word stands in docs/deck.md quoted ("word") or as code (`word`),
/// and each value of the table has a word of its own.
template <typename Value>
void expect_documented(const Words<Value>& words, const std::string& key) {
  static const std::string doc = deck_doc();
  ASSERT_FALSE(doc.empty());
  for (const auto& [word, value] : words) {
    const bool named = doc.find('"' + word + '"') != std::string::npos ||
                       doc.find('`' + word + '`') != std::string::npos;
    EXPECT_TRUE(named) << key << ": docs/deck.md does not name '" << word << "'";
    EXPECT_EQ(word_for(words, value), word) << key << ": two words for one value";
  }
}

TEST(DeckWords, EveryWordIsDocumented) {
  expect_documented(mobility_words, "mobility");
  expect_documented(surface_mobility_words, "surface_mobility");
  expect_documented(surface_field_words, "surface_field");
  expect_documented(high_field_words, "high_field");
  expect_documented(driving_force_words, "driving_force");
  expect_documented(bandgap_narrowing_words, "bandgap_narrowing");
  expect_documented(mesh_type_words, "mesh type");
  expect_documented(linear_solver_words, "linear_solver");
  expect_documented(contact_type_words, "contact type");
  expect_documented(doping_species_words, "species");
  expect_documented(doping_profile_words, "profile");
}

TEST(DeckWords, ReportsWriteTheWordTheDeckReads) {
  EXPECT_EQ(word_for(mobility_words, MobilityModel::caughey_thomas), "caughey_thomas");
  EXPECT_EQ(words_of(linear_solver_words),
            (std::vector<std::string>{"direct", "iterative", "auto"}));
}

}  // namespace
}  // namespace tessera::io_detail

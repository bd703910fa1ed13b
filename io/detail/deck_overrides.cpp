// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_overrides.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

#include "io/detail/deck_suggest.hpp"
#include "io/detail/deck_values.hpp"
#include "io/detail/split.hpp"

namespace tessera::io_detail {

namespace {

struct Override {
  std::string key;                ///< as written, for messages
  std::vector<std::string> path;  ///< the key's segments
  std::string value;              ///< as written
  bool bare_parameter = false;    ///< "--set NAME=V": must name a parameter of the deck
};

std::string trimmed(std::string_view text) {
  auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return std::string(text);
}

std::optional<Override> parse_override(const std::string& text, DeckProblems& problems) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    problems.add_for_override(trimmed(text),
                              "expected KEY=VALUE (e.g. --set mesh.x.max_spacing=0.1)");
    return std::nullopt;
  }
  Override result{trimmed(std::string_view(text).substr(0, equals)),
                  {},
                  trimmed(std::string_view(text).substr(equals + 1))};
  result.path = split_at(result.key, '.');
  // A bare name is a parameter: "--set Na=1e17".
  if (result.path.size() == 1) {
    result.path.insert(result.path.begin(), "parameters");
    result.bare_parameter = true;
  }
  if (std::any_of(result.path.begin(), result.path.end(),
                  [](const std::string& segment) { return segment.empty(); })) {
    problems.add_for_override(result.key,
                              "the key has an empty part; write a dotted path such "
                              "as mesh.x.max_spacing or a parameter name");
    return std::nullopt;
  }
  return result;
}

/// A one-entry table {"value": VALUE}: VALUE read as TOML if it is a single
/// TOML value, else as a plain string ("2*W" is an expression).
toml::table parse_override_value(const std::string& value) {
  try {
    toml::table parsed = toml::parse("value = " + value);
    if (parsed.size() == 1 && parsed.contains("value")) return parsed;
  } catch (const toml::parse_error&) {
    // Not TOML: a plain string, below.
  }
  toml::table plain;
  plain.insert("value", value);
  return plain;
}

bool is_index(const std::string& segment) {
  return !segment.empty() && std::all_of(segment.begin(), segment.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

/// The position of the element named `segment` (by its `name`, else by its
/// index) in `array`, or nullopt.
std::optional<std::size_t> element_position(const toml::array& array, const std::string& segment) {
  for (std::size_t i = 0; i < array.size(); ++i) {
    const toml::table* element = array.get(i)->as_table();
    const auto* name = element ? element->get_as<std::string>("name") : nullptr;
    if (name && name->get() == segment) return i;
  }
  if (is_index(segment) && segment.size() < 10 && std::stoul(segment) < array.size()) {
    return std::stoul(segment);
  }
  return std::nullopt;
}

std::string element_names(const toml::array& array) {
  std::vector<std::string> names;
  for (const toml::node& node : array) {
    const toml::table* element = node.as_table();
    const auto* name = element ? element->get_as<std::string>("name") : nullptr;
    if (name) names.push_back(name->get());
  }
  return quoted_list(names);
}

/// Walks an override's path, creating missing tables on the way.
class OverrideApplier {
 public:
  OverrideApplier(const Override& override, DeckProblems& problems)
      : override_(override), problems_(problems) {}

  void apply(toml::table& deck) {
    if (override_.bare_parameter && !names_a_parameter(deck)) return;
    toml::node* container = &deck;
    const std::vector<std::string>& path = override_.path;
    for (std::size_t i = 0; i + 1 < path.size() && container != nullptr; ++i) {
      container = step_into(*container, i);
    }
    if (container != nullptr) assign(*container, path.size() - 1);
  }

 private:
  std::string prefix(std::size_t n) const {
    std::string text;
    for (std::size_t i = 0; i < n; ++i) text += (i ? "." : "") + override_.path[i];
    return text.empty() ? std::string("the deck") : "'" + text + "'";
  }

  void fail(const std::string& message) { problems_.add_for_override(override_.key, message); }

  /// A misspelt parameter would otherwise define a new one that nothing
  /// uses, and the run (or every variant of a study) would silently ignore it.
  bool names_a_parameter(const toml::table& deck) {
    const std::string& name = override_.path[1];
    const toml::table* parameters = deck["parameters"].as_table();
    if (parameters != nullptr && parameters->contains(name)) return true;
    std::vector<std::string> names;
    if (parameters != nullptr)
      for (auto&& [key, node] : *parameters) names.emplace_back(key.str());
    fail("the deck has no parameter '" + name + "'" + did_you_mean(name, names) +
         (names.empty() ? std::string(" (it defines none)")
                        : " (parameters: " + quoted_list(names) + ")") +
         "; to add one, write --set parameters." + name + "=VALUE");
    return false;
  }

  /// The child `path[i]` of `container`, made an empty table if absent.
  toml::node* step_into(toml::node& container, std::size_t i) {
    const std::string& segment = override_.path[i];
    if (toml::table* table = container.as_table()) {
      if (toml::node* child = table->get(segment)) return child;
      auto [it, inserted] = table->insert_or_assign(segment, toml::table{});
      problems_.mark_from_override(it->second, override_.key);
      return &it->second;
    }
    if (toml::array* array = container.as_array()) {
      if (std::optional<std::size_t> position = element_position(*array, segment)) {
        return array->get(*position);
      }
      fail(prefix(i) + " has no element named '" + segment + "' (names: " + element_names(*array) +
           "; or use a 0-based index below " + std::to_string(array->size()) + ")");
      return nullptr;
    }
    fail(prefix(i) + " is " + describe_type(container) + ", so it has no '" + segment + "'");
    return nullptr;
  }

  /// Sets `path[last]` of `container` to the override's value.
  void assign(toml::node& container, std::size_t last) {
    const std::string& segment = override_.path[last];
    toml::table holder = parse_override_value(override_.value);
    toml::node& value = *holder.get("value");
    if (toml::table* table = container.as_table()) {
      auto [it, inserted] = table->insert_or_assign(segment, std::move(value));
      problems_.mark_from_override(it->second, override_.key);
    } else if (toml::array* array = container.as_array()) {
      std::optional<std::size_t> position = element_position(*array, segment);
      if (!position) {
        fail(prefix(last) + " has no element '" + segment + "' (it has " +
             std::to_string(array->size()) + " elements; new ones cannot be added with --set)");
        return;
      }
      auto it = array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*position),
                               std::move(value));
      problems_.mark_from_override(*it, override_.key);
    } else {
      fail(prefix(last) + " is " + describe_type(container) + ", so it has no '" + segment + "'");
    }
  }

  const Override& override_;
  DeckProblems& problems_;
};

}  // namespace

void apply_overrides(toml::table& deck, const std::vector<std::string>& overrides,
                     DeckProblems& problems) {
  for (const std::string& text : overrides) {
    if (std::optional<Override> override = parse_override(text, problems)) {
      OverrideApplier(*override, problems).apply(deck);
    }
  }
}

}  // namespace tessera::io_detail

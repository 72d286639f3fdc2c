// An enum's names as a table, and the lookups every such table needs: one idiom for the enums whose words
// appear on command lines, in Python keywords and in reports. A table is either of (value, name) pairs
// (`NameEntry`) or of a library's info rows (codec's `kFormats`, `kProfiles`), which say how they hold the
// two by `entry_value`/`entry_name` beside their struct; both are found by argument-dependent lookup.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "util/error.h"

namespace pvtc {

template <typename E>
using NameEntry = std::pair<E, std::string_view>;

template <typename E>
constexpr E entry_value(const NameEntry<E>& e) {
  return e.first;
}
template <typename E>
constexpr std::string_view entry_name(const NameEntry<E>& e) {
  return e.second;
}

// The name of `value` in `table`, or `otherwise` where the table has none.
template <typename Row, size_t N, typename E>
constexpr std::string_view name_in(const Row (&table)[N], E value, std::string_view otherwise) {
  for (const auto& row : table)
    if (entry_value(row) == value) return entry_name(row);
  return otherwise;
}

// The value named `name` in `table`, if any.
template <typename Row, size_t N>
constexpr auto value_in(const Row (&table)[N], std::string_view name)
    -> std::optional<decltype(entry_value(table[0]))> {
  for (const auto& row : table)
    if (entry_name(row) == name) return entry_value(row);
  return std::nullopt;
}

// The names in table order for help texts and messages: "a, b or c" (`last_separator` joins the last two).
template <typename Row, size_t N>
std::string names_of(const Row (&table)[N], std::string_view last_separator = " or ") {
  std::string out;
  for (size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? last_separator : std::string_view(", ");
    out += entry_name(table[i]);
  }
  return out;
}

// The names in table order as a list (CLI11's IsMember takes one).
template <typename Row, size_t N>
std::vector<std::string> name_list(const Row (&table)[N]) {
  std::vector<std::string> names;
  for (const auto& row : table) names.emplace_back(entry_name(row));
  return names;
}

// The value named `name` in `table`, or a FieldError "{field} must be a, b or c, not 'name'": the message
// every front end shows with its own spelling of the field (util/error.h).
template <typename Row, size_t N>
auto parse_or_throw(const Row (&table)[N], std::string_view name, std::string_view field) {
  if (const auto v = value_in(table, name)) return *v;
  throw FieldError("{" + std::string(field) + "} must be " + names_of(table) + ", not '" + std::string(name) + "'");
}

}  // namespace pvtc

// An enum's names as a table of (value, name) pairs, and the two lookups every such table needs: one idiom
// for the enums whose words appear on command lines and in reports (codec's decode kernels, reference's pixel
// loops, conform's verdicts and outcomes).
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace pvtc {

template <typename E>
using NameEntry = std::pair<E, std::string_view>;

// The name of `value` in `table`, or `otherwise` where the table has none.
template <typename E, size_t N>
constexpr std::string_view name_in(const NameEntry<E> (&table)[N], E value, std::string_view otherwise) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return otherwise;
}

// The value named `name` in `table`, if any.
template <typename E, size_t N>
constexpr std::optional<E> value_in(const NameEntry<E> (&table)[N], std::string_view name) {
  for (const auto& [v, n] : table)
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace pvtc

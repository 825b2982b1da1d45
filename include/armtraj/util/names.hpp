#pragma once
/// @file names.hpp
/// The one string ↔ enum convention. Each enum E specialises EnumNames<E> next to its definition with
/// `what` (e.g. "a mode") and `table` (value, name pairs); to_string and from_string read that table, and
/// every parser reports an unknown name with not_a_name<E>() — the same words everywhere.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace armtraj::util {

template <class E>
struct EnumNames;  // specialised per enum: static constexpr std::string_view what; static constexpr table

/// The enum value named `text`, or nothing.
template <class E>
std::optional<E> from_string(std::string_view text) {
  for (const auto& [v, n] : EnumNames<E>::table)
    if (n == text) return v;
  return std::nullopt;
}

/// The name of `value` (the table covers every value).
template <class E>
const char* name_of(E value) {
  for (const auto& [v, n] : EnumNames<E>::table)
    if (v == value) return n.data();
  return "?";
}

/// "'a', 'b' or 'c'".
template <class E>
std::string name_list() {
  const auto& t = EnumNames<E>::table;
  std::string s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i) s += i + 1 == t.size() ? " or " : ", ";
    s += "'" + std::string(t[i].second) + "'";
  }
  return s;
}

/// "value 'x' is not a mode, expected 'synchronized' or 'per-joint'".
template <class E>
std::string not_a_name(std::string_view text) {
  return "value '" + std::string(text) + "' is not " + std::string(EnumNames<E>::what) + ", expected " +
         name_list<E>();
}

/// Levenshtein distance, used to suggest the nearest valid key or name.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace armtraj::util

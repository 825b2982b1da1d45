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
#include <vector>

#include "armtraj/error.hpp"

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
    if (i) s.append(i + 1 == t.size() ? " or " : ", ");
    s.append(1, '\'').append(t[i].second).append(1, '\'');
  }
  return s;
}

/// "value 'x' is not a mode, expected 'synchronized' or 'per-joint'". (Built by append: GCC 12 warns falsely
/// about operator+ chains of temporaries, -Wrestrict.)
template <class E>
std::string not_a_name(std::string_view text) {
  std::string s = "value '";
  s.append(text).append("' is not ").append(EnumNames<E>::what).append(", expected ").append(name_list<E>());
  return s;
}

/// The enum value named `text`; throws InputError "<field>: value 'x' is not …, expected …" naming `field`.
template <class E>
E parse_name(std::string_view text, const std::string& field) {
  if (const auto v = from_string<E>(text)) return *v;
  std::string message = field;
  message.append(": ").append(not_a_name<E>(text));
  throw InputError(message, field);
}

/// The one rule for names from any source (robot and joint names of YAML and URDF files, task names, file
/// stems): 1 to kMaxNameBytes bytes of valid UTF-8 (no overlong forms, surrogates or code points above
/// U+10FFFF) without control characters (U+0000–U+001F, U+007F–U+009F). Returns what is wrong ("" when none),
/// e.g. "contains the control character U+000A, expected printable text".
inline constexpr std::size_t kMaxNameBytes = 200;
std::string name_problem(std::string_view name);

/// Position of the first byte of `s` that is not part of well-formed UTF-8 (a truncated, overlong or surrogate
/// sequence, or a stray byte), or npos.
std::size_t invalid_utf8(std::string_view s);

/// "a, b or c".
std::string or_list(const std::vector<std::string>& names);

/// The checks of every registry's add(): throws std::invalid_argument when `name` is empty or not of [a-z0-9_-],
/// already `taken`, or the entry has no factory. `kind` names the registry in the message ("optimizer").
void check_new_entry(std::string_view kind, const std::string& name, bool taken, bool has_factory);

/// Levenshtein distance, used to suggest the nearest valid key or name.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace armtraj::util

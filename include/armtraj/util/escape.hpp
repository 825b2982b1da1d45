#pragma once
/// @file escape.hpp
/// Escapers for the text formats the library writes by hand (every other format goes through its library).
#include <string>
#include <string_view>

namespace armtraj::util {

/// `s` as a gnuplot single-quoted string literal: `'` doubled (the only escape gnuplot knows inside
/// single quotes), control characters (which would end the command) replaced by spaces.
std::string gnuplot_string(std::string_view s);

/// A CSV field (RFC 4180): quoted, with doubled quotes, when it holds a comma, quote or line break.
std::string csv_field(const std::string& s);

/// JSON text made safe inside an HTML <script> element: every '<', '>' and '&' written as its \u escape. They occur
/// only inside JSON strings, where the escape means the same character, and without them the text can neither close
/// the element nor start markup (`</script>`, `<!--`).
std::string json_in_script(std::string_view json);

}  // namespace armtraj::util

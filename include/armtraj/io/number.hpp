#pragma once
/// @file number.hpp
/// The one number syntax of every input (task and robot files, command-line flags, Python strings): a decimal
/// number ("1.5", "-2e-3", the subnormal "5e-324") or a multiple of π ("pi", "-pi/2", "2*pi", "0.5*pi/3").
#include <optional>
#include <string_view>

namespace armtraj::io {

/// The finite value of `text`, or nothing when it is not a number of that syntax, not finite (nan, inf,
/// 1e999), empty or padded with spaces at either end.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

}  // namespace armtraj::io

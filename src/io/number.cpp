#include "armtraj/io/number.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

namespace armtraj::io {

namespace {
/// A plain decimal number filling all of `s` (strtod: subnormals are accepted, overflow is not).
std::optional<double> decimal(const std::string& s) {
  if (s.empty()) return std::nullopt;
  for (char c : s)  // decimal digits, sign, point and exponent only: no hex, no "inf"/"nan" spellings
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E'))
      return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// [sign] [factor*] pi [/divisor], spaces ignored.
std::optional<double> pi_multiple(std::string s) {
  std::erase(s, ' ');
  double sign = 1;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    sign = s[0] == '-' ? -1 : 1;
    s.erase(0, 1);
  }
  const auto pos = s.find("pi");
  if (pos == std::string::npos) return std::nullopt;
  std::string pre = s.substr(0, pos), post = s.substr(pos + 2);
  double factor = 1, divisor = 1;
  if (!pre.empty()) {
    if (pre.back() != '*') return std::nullopt;
    pre.pop_back();
    const auto f = decimal(pre);
    if (!f) return std::nullopt;
    factor = *f;
  }
  if (!post.empty()) {
    if (post[0] != '/') return std::nullopt;
    const auto d = decimal(post.substr(1));
    if (!d || *d == 0) return std::nullopt;
    divisor = *d;
  }
  const double v = sign * factor * std::numbers::pi / divisor;
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}
}  // namespace

std::optional<double> parse_number(std::string_view text) {
  const std::string s(text);
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front())) ||
      std::isspace(static_cast<unsigned char>(s.back())))
    return std::nullopt;
  if (s.find("pi") != std::string::npos) return pi_multiple(s);
  return decimal(s);
}

}  // namespace armtraj::io

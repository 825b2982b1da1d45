#include "armtraj/io/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

namespace armtraj::io {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

YamlReader YamlReader::from_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(fmt::format("{}: cannot open file (no such regular file)", path));
  try {
    return YamlReader(YAML::LoadFile(path), path);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: malformed YAML: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

void YamlReader::fail(const YAML::Node& n, const std::string& path, const std::string& message) const {
  const auto m = n.Mark();
  if (m.line >= 0) throw InputError(fmt::format("{}:{}:{}: {}: {}", file_, m.line + 1, m.column + 1, path, message));
  throw InputError(fmt::format("{}: {}: {}", file_, path, message));
}

void YamlReader::require_map(const YAML::Node& n, const std::string& path) const {
  if (!n.IsMap()) fail(n, path, "expected a mapping (key: value)");
}
void YamlReader::require_sequence(const YAML::Node& n, const std::string& path) const {
  if (!n.IsSequence()) fail(n, path, "expected a list");
}

void YamlReader::check_keys(const YAML::Node& n, const std::string& path, std::initializer_list<const char*> allowed) const {
  require_map(n, path);
  for (const auto& kv : n) {
    const auto key = kv.first.as<std::string>();
    bool ok = false;
    std::string nearest;
    std::size_t best = 1000;
    for (const char* a : allowed) {
      if (key == a) ok = true;
      const auto d = edit_distance(key, a);
      if (d < best) { best = d; nearest = a; }
    }
    if (!ok) {
      const std::string p = path.empty() ? key : path + "." + key;
      fail(kv.first, p, fmt::format("unknown key '{}'{}", key, nearest.empty() ? "" : fmt::format(" (did you mean '{}'?)", nearest)));
    }
  }
}

YAML::Node YamlReader::required(const YAML::Node& n, const std::string& path, const char* key) const {
  require_map(n, path);
  const YAML::Node c = n[key];
  const std::string p = path.empty() ? key : path + "." + key;
  if (!c) fail(n, p, "missing required key");
  return c;
}

static bool parse_pi_expr(std::string s, double& out) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  double sign = 1;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) { sign = s[0] == '-' ? -1 : 1; s.erase(0, 1); }
  double factor = 1, divisor = 1;
  const auto pos = s.find("pi");
  if (pos == std::string::npos) return false;
  std::string pre = s.substr(0, pos), post = s.substr(pos + 2);
  try {
    if (!pre.empty()) {
      if (pre.back() != '*') return false;
      pre.pop_back();
      std::size_t used = 0;
      factor = std::stod(pre, &used);
      if (used != pre.size()) return false;
    }
    if (!post.empty()) {
      if (post[0] != '/') return false;
      post.erase(0, 1);
      std::size_t used = 0;
      divisor = std::stod(post, &used);
      if (used != post.size() || divisor == 0) return false;
    }
  } catch (...) {
    return false;
  }
  out = sign * factor * std::numbers::pi / divisor;
  return true;
}

double YamlReader::number(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "expected a number");
  const std::string s = n.Scalar();
  double v = 0;
  std::string lower = s;
  for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
    fail(n, path, fmt::format("value '{}' is not finite, expected a finite number", s));
  if (!parse_pi_expr(s, v)) {
    try {
      std::size_t used = 0;
      v = std::stod(s, &used);
      if (used != s.size()) throw std::invalid_argument("trailing");
    } catch (...) {
      fail(n, path, fmt::format("value '{}' is not a number", s));
    }
  }
  if (!std::isfinite(v)) fail(n, path, fmt::format("value '{}' is not finite, expected a finite number", s));
  return v;
}

double YamlReader::positive(const YAML::Node& n, const std::string& path) const {
  const double v = number(n, path);
  if (v <= 0) fail(n, path, fmt::format("value {} must be > 0", v));
  return v;
}

std::string YamlReader::string(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "expected a string");
  return n.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& path, std::optional<std::size_t> size) const {
  require_sequence(n, path);
  if (size && n.size() != *size) fail(n, path, fmt::format("has {} entries, expected {}", n.size(), *size));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], fmt::format("{}[{}]", path, i)));
  return out;
}

long long YamlReader::integer(const YAML::Node& n, const std::string& path, long long lo, long long hi) const {
  if (!n.IsScalar()) fail(n, path, "expected an integer");
  long long v = 0;
  try {
    std::size_t used = 0;
    v = std::stoll(n.Scalar(), &used);
    if (used != n.Scalar().size()) throw std::invalid_argument("trailing");
  } catch (...) {
    fail(n, path, fmt::format("value '{}' is not an integer", n.Scalar()));
  }
  if (v < lo || v > hi) fail(n, path, fmt::format("value {} out of range, expected {}..{}", v, lo, hi));
  return v;
}

}  // namespace armtraj::io

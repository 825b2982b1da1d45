#include "io/yaml_reader.hpp"
#include "io/text_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include "armtraj/io/number.hpp"
#include "armtraj/util/names.hpp"

namespace armtraj::io {

namespace {

/// Line and column (1-based) of byte `pos` in `text`.
std::pair<std::size_t, std::size_t> line_col(const std::string& text, std::size_t pos) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

/// Counts the documents of a stream (at most 2). yaml-cpp 0.7's LoadAll loops forever on some malformed
/// streams (e.g. a lone ','), restarting a document at the same place: that is reported as `stuck`.
struct DocumentCount {
  std::size_t count = 0;
  bool stuck = false;
  YAML::Mark first, second;
};
class DocumentCounter : public YAML::EventHandler {
 public:
  explicit DocumentCounter(DocumentCount& c) : c_(c) {}
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++c_.count == 1)
      c_.first = m;
    else if (c_.count == 2)
      c_.second = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  DocumentCount& c_;
};
DocumentCount count_documents(const std::string& text) {
  DocumentCount c;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter h(c);
  while (c.count < 2 && parser.HandleNextDocument(h)) {
  }
  c.stuck = c.count == 2 && c.second.pos <= c.first.pos;
  return c;
}

/// Rejects non-scalar keys and duplicate keys anywhere in the tree (aliases are visited once).
void check_tree(const YamlReader& r, const YAML::Node& n, const std::string& path, std::set<std::size_t>& seen,
                int depth) {
  if (depth > 64) r.fail(n, path, "nested deeper than 64 levels");
  if (!n.IsMap() && !n.IsSequence()) return;
  if (!seen.insert(static_cast<std::size_t>(n.Mark().pos)).second) return;
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) check_tree(r, n[i], fmt::format("{}[{}]", path, i), seen, depth + 1);
    return;
  }
  std::map<std::string, YAML::Mark> keys;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar())
      r.fail(kv.first, path.empty() ? "(key)" : path + ".(key)", "a key must be a plain string, not a list or mapping");
    const std::string key = kv.first.Scalar();
    const std::string p = path.empty() ? key : path + "." + key;
    const auto [it, fresh] = keys.emplace(key, kv.first.Mark());
    if (!fresh)
      r.fail(kv.first, p,
             fmt::format("duplicate key '{}' (first given at line {}); give each key once", key, it->second.line + 1));
    check_tree(r, kv.second, p, seen, depth + 1);
  }
}
}  // namespace

YamlReader YamlReader::from_file(const std::string& path) {
  return from_text(read_input_file(path), path);
}

YamlReader YamlReader::from_text(const std::string& text, const std::string& file) {
  if (const auto bad = util::invalid_utf8(text); bad != std::string::npos) {
    const auto [l, c] = line_col(text, bad);
    throw InputError(fmt::format("{}:{}:{}: not UTF-8 text (byte 0x{:02x}); save the file as UTF-8", file, l, c,
                                 static_cast<unsigned char>(text[bad])));
  }
  if (text.find('\0') != std::string::npos) {
    const auto [l, c] = line_col(text, text.find('\0'));
    throw InputError(fmt::format("{}:{}:{}: NUL byte in the text, expected YAML", file, l, c));
  }
  YAML::Node root;
  try {
    const DocumentCount docs = count_documents(text);
    if (docs.stuck)
      throw InputError(fmt::format("{}:{}:{}: malformed YAML: the parser cannot continue here", file,
                                   docs.second.line + 1, docs.second.column + 1));
    if (docs.count == 0) throw InputError(fmt::format("{}: empty file, expected a YAML mapping", file));
    if (docs.count > 1)
      throw InputError(fmt::format("{}:{}:{}: a second YAML document ('---'), expected exactly one", file,
                                   docs.second.line + 1, docs.second.column + 1));
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: malformed YAML: {}", file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  YamlReader r(root, file);
  std::set<std::size_t> seen;
  check_tree(r, r.root(), "", seen, 0);
  return r;
}

std::string YamlReader::name(const YAML::Node& n, const std::string& path) const {
  std::string s = string(n, path);
  if (const auto p = util::name_problem(s); !p.empty()) fail(n, path, fmt::format("name {}", p));
  return s;
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "expected true or false");
  const std::string& s = n.Scalar();
  if (n.Tag() == "!")  // quoted: a string, not a boolean
    fail(n, path, fmt::format("value '{}' is a quoted string, expected true or false without quotes", s));
  if (s == "true") return true;
  if (s == "false") return false;
  fail(n, path, fmt::format("value '{}' is not a boolean, expected true or false", s));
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

void YamlReader::check_keys(const YAML::Node& n, const std::string& path,
                            std::initializer_list<const char*> allowed) const {
  require_map(n, path);
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) fail(kv.first, path, "a key must be a plain string");
    const auto key = kv.first.Scalar();
    bool ok = false;
    std::string nearest;
    std::size_t best = 1000;
    for (const char* a : allowed) {
      if (key == a) ok = true;
      const auto d = util::edit_distance(key, a);
      if (d < best) {
        best = d;
        nearest = a;
      }
    }
    if (!ok) {
      const std::string p = path.empty() ? key : path + "." + key;
      fail(
          kv.first, p,
          fmt::format("unknown key '{}'{}", key, nearest.empty() ? "" : fmt::format(" (did you mean '{}'?)", nearest)));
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

double YamlReader::number(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "expected a number");
  const std::string& s = n.Scalar();
  const auto v = parse_number(s);
  if (v) return *v;
  std::string lower = s;
  for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool numeric = !s.empty() && s.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos || numeric)
    fail(n, path, fmt::format("value '{}' is not finite, expected a finite number such as 1.5, -2e-3 or pi/2", s));
  fail(n, path, fmt::format("value '{}' is not a number, expected a number such as 1.5, -2e-3 or pi/2", s));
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

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& path,
                                        std::optional<std::size_t> size) const {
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

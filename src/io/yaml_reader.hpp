#pragma once
/// @file yaml_reader.hpp
/// Strict YAML reading shared by robot and task files: every error names the file, line:column,
/// the field path, the value and what was expected; unknown keys suggest the nearest valid key.
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "armtraj/io/error.hpp"

namespace armtraj::io {

class YamlReader {
 public:
  /// Loads `path`; throws InputError on a missing file or malformed YAML (file:line:column).
  /// Strict: UTF-8 only, exactly one document, plain-string keys, no duplicate key anywhere.
  static YamlReader from_file(const std::string& path);
  /// The same checks on text already read; `file` names it in messages.
  static YamlReader from_text(const std::string& text, const std::string& file);
  YamlReader(YAML::Node root, std::string file) : root_(std::move(root)), file_(std::move(file)) {}

  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::string& file() const { return file_; }

  /// Throws InputError unless every key of map `n` is in `allowed` (suggests the nearest one).
  void check_keys(const YAML::Node& n, const std::string& path, std::initializer_list<const char*> allowed) const;
  void require_map(const YAML::Node& n, const std::string& path) const;
  void require_sequence(const YAML::Node& n, const std::string& path) const;
  /// Required child `key` of map `n`.
  [[nodiscard]] YAML::Node required(const YAML::Node& n, const std::string& path, const char* key) const;

  /// A finite number (accepts "pi", "-pi/2", "2*pi", "0.5*pi" forms for angles).
  [[nodiscard]] double number(const YAML::Node& n, const std::string& path) const;
  [[nodiscard]] double positive(const YAML::Node& n, const std::string& path) const;
  /// `true` or `false` only (YAML 1.1 spellings such as yes/no/on/off are errors).
  [[nodiscard]] bool boolean(const YAML::Node& n, const std::string& path) const;
  /// A display name: 1–200 bytes of printable UTF-8 (no control characters).
  [[nodiscard]] std::string name(const YAML::Node& n, const std::string& path) const;
  [[nodiscard]] std::string string(const YAML::Node& n, const std::string& path) const;
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& n, const std::string& path,
                                            std::optional<std::size_t> size = {}) const;
  [[nodiscard]] long long integer(const YAML::Node& n, const std::string& path, long long lo, long long hi) const;

  /// "file:line:column: path: message"
  [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& message) const;

 private:
  YAML::Node root_;
  std::string file_;
};

}  // namespace armtraj::io

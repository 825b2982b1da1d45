#include "armtraj/util/escape.hpp"

namespace armtraj::util {

std::string gnuplot_string(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'')
      out += "''";
    else if (u < 0x20 || u == 0x7f)
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string json_in_script(std::string_view json) {
  std::string s;
  s.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      s += "\\u003c";
    else if (c == '>')
      s += "\\u003e";
    else if (c == '&')
      s += "\\u0026";
    else
      s += c;
  }
  return s;
}

}  // namespace armtraj::util

#include "io/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "armtraj/error.hpp"

namespace armtraj::io {

namespace {
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
}

std::string read_input_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: cannot open file (no such regular file)", path));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot read ({})", path, ec.message()));
  if (size > kMaxFileBytes)
    throw InputError(
        fmt::format("{}: {} bytes, expected at most {} for a robot or task file", path, size, kMaxFileBytes));
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  if (!f.good() && !f.eof()) throw InputError(fmt::format("{}: cannot read", path));
  return ss.str();
}

}  // namespace armtraj::io

// libFuzzer harness: the command line. The input is split at NUL bytes into arguments; parsing and value
// checks must end in success, a CLI11 parse error (exit 2 in the program) or one InputError. No command runs.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "armtraj/io/error.hpp"
#include "cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = {"armtraj"};
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  args.push_back(cur);
  if (args.size() > 64) return 0;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  CLI::App app{"armtraj"};
  armtraj::cli::Args a;
  const auto c = armtraj::cli::define(app, a);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    armtraj::cli::check_values(a, c);
    (void)armtraj::cli::one_line(a.qtext + a.out + a.plan.out);
    (void)armtraj::cli::default_out(a.plan.task);
  } catch (const CLI::ParseError&) {
  } catch (const armtraj::io::InputError&) {
  }
  return 0;
}

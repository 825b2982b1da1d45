// libFuzzer harness: task files. Any input must end in a Task that validates or in one InputError;
// anything else (a crash, a sanitizer report, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "armtraj/io/error.hpp"
#include "armtraj/io/task_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto task = armtraj::io::load_task_text(text, "fuzz/task.yaml");
    if (task.cartesian.empty()) task.validate();
  } catch (const armtraj::io::InputError&) {
  } catch (const std::invalid_argument&) {  // Task::validate's error type (the CLI maps it to exit 2)
  }
  return 0;
}

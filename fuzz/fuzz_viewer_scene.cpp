// libFuzzer harness: the scene document `armtraj view DIR` reads (viewer_scene.json, a file the user may edit). Any
// input must give a page or one InputError; anything else (a crash, a sanitizer report, another exception) is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "armtraj/io/error.hpp"
#include "armtraj/io/viewer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)armtraj::io::viewer_page(text, "fuzz/viewer_scene.json");
  } catch (const armtraj::io::InputError&) {
  }
  return 0;
}

// libFuzzer harness: cell files for the paper arm. Any input must end in a valid cell — whose collision model builds
// and gives a distance that is a number at the arm's zero configuration — or in one InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "armtraj/cell/collision_model.hpp"
#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const armtraj::robot::Robot arm = armtraj::robot::paper_robot();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto cell = armtraj::io::load_cell_text(text, "fuzz/cell.yaml", arm);
    cell.validate(arm);
    const armtraj::cell::CollisionModel model(arm, cell, 1);
    const auto d = model.min_distance(armtraj::robot::JointVector::Zero(6));
    if (std::isnan(d.first)) std::abort();
  } catch (const armtraj::io::InputError&) {
  }
  return 0;
}

#pragma once
/// @file error.hpp
/// The io module's names for the library's error types (armtraj/error.hpp).
#include "armtraj/error.hpp"

namespace armtraj::io {
using armtraj::InputError;
using armtraj::OutputError;
}  // namespace armtraj::io

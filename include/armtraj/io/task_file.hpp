#pragma once
/// @file task_file.hpp
/// Task files (YAML; schema in docs/file-formats.md, example examples/paper_task.yaml).
#include <string>

#include "armtraj/plan/task.hpp"

namespace armtraj::io {

/// Reads and validates a task file. Relative robot paths resolve against the task file's folder.
/// Throws InputError naming file:line:column, the field, the value and what was expected.
plan::Task load_task(const std::string& path);
/// The same for text already read (`path` names it in messages and anchors relative robot paths).
plan::Task load_task_text(const std::string& text, const std::string& path);

}  // namespace armtraj::io

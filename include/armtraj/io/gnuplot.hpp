#pragma once
/// @file gnuplot.hpp
/// gnuplot as a renderer: scripts are files run by an argument vector (never a shell), and every text
/// placed in a script goes through gnuplot_string().
#include <string>
#include <string_view>
#include <vector>

#include "armtraj/io/output_folder.hpp"
#include "armtraj/util/escape.hpp"

namespace armtraj::io {

using util::gnuplot_string;  // every text placed in a script goes through it (util/escape.hpp)

/// True when a `gnuplot` executable is on PATH.
bool have_gnuplot();

/// Stages `script` as `script_name` in `folder`, runs gnuplot on it there (time limit 300 s), adopts
/// each of `outputs` that it produced, and drops the script unless `keep_script`. Returns false when
/// gnuplot failed or is missing.
bool render_gnuplot(OutputFolder& folder, const std::string& script_name, const std::string& script,
                    const std::vector<std::string>& outputs, bool keep_script,
                    std::vector<std::string>* produced = nullptr);

}  // namespace armtraj::io

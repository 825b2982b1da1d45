#include "armtraj/io/gnuplot.hpp"

#include "armtraj/io/process.hpp"

namespace armtraj::io {

bool have_gnuplot() {
  return find_program("gnuplot").has_value();
}

bool render_gnuplot(OutputFolder& folder, const std::string& script_name, const std::string& script,
                    const std::vector<std::string>& outputs, bool keep_script, std::vector<std::string>* produced) {
  const auto exe = find_program("gnuplot");
  if (!exe) return false;
  folder.write(script_name, script);
  const auto r = run_program(*exe, {script_name}, folder.staging(), 300.0);
  for (const auto& o : outputs) {
    if (folder.adopt(o) && produced) produced->push_back(o);
  }
  if (!keep_script) folder.discard(script_name);
  return r.started && !r.timed_out && r.exit_code == 0;
}

}  // namespace armtraj::io

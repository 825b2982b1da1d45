// The html output: the 3-D viewer page and its scene document (io/viewer.hpp).
#include "armtraj/io/viewer.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io::writers {

void write_viewer(const Context& c, OutputFolder& f, WriteReport&) {
  const auto files = viewer_files(c.out);
  f.write(kViewerScene, files.scene);
  f.write(kViewerPage, files.page);
}

}  // namespace armtraj::io::writers

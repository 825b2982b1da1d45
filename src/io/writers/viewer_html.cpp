// The html output: the 3-D viewer page and its scene document (io/viewer.hpp).
#include "armtraj/io/viewer.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io::writers {

void write_viewer(const Context& c, OutputFolder& f, WriteReport&) {
  const std::string scene = viewer_scene(c.out);
  f.write(kViewerScene, scene);
  f.write(kViewerPage, viewer_page(scene));
}

}  // namespace armtraj::io::writers

// The built-in trajectory schemes: a new one is its own file plus one line here.
#include "armtraj/scheme/bspline.hpp"
#include "armtraj/scheme/smooth.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "armtraj/scheme/stop.hpp"

namespace armtraj::scheme {

Entries& builtin_schemes() {
  static Entries r = {
      {"spline353", "3-5-3 / N-waypoint", "cubic-quintic-cubic (N = 4) and its N-waypoint scheme; durations optimised",
       false, false, false, [](Input in) { return std::make_unique<Spline353>(in); }},
      {"smooth", "smooth (jerk-limited, time-optimal)",
       "third-order segments between searched waypoint states, synchronized, no wind-up", true, true, true,
       [](Input in) { return std::make_unique<Smooth>(std::move(in)); }, true, true},
      {"bspline", "quintic B-spline (C4)", "C4 quintic B-spline through the waypoints; knot intervals optimised", false,
       false, true, [](Input in) { return std::make_unique<BSpline>(in); }},
      {"stop", "stop at every waypoint", "time-optimal jerk-limited rest-to-rest through every waypoint (baseline)",
       true, true, true, [](Input in) { return std::make_unique<Stop>(std::move(in)); }, false, true},
  };
  return r;
}

}  // namespace armtraj::scheme

// The built-in trajectory schemes: a new one is its own file plus one entry here.
#include "armtraj/scheme/bspline.hpp"
#include "armtraj/scheme/smooth.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "armtraj/scheme/stop.hpp"
#include "armtraj/scheme/topp.hpp"

namespace armtraj::scheme {

Entries& builtin_schemes() {
  static Entries r = {
      {.name = "spline353",
       .label = "3-5-3 / N-waypoint",
       .summary = "cubic-quintic-cubic (N = 4) and its N-waypoint scheme; durations optimised",
       .make = [](Input in) { return std::make_unique<Spline353>(in); }},
      {.name = "smooth",
       .label = "smooth (jerk-limited, time-optimal)",
       .summary = "third-order segments between searched waypoint states, synchronized, no wind-up",
       .own_solver = true,
       .synchronized_only = true,
       .jerk_limited = true,
       .make =
           [](Input in) {
             SmoothOptions o;
             o.threads = in.threads;
             return std::make_unique<Smooth>(std::move(in), o);
           },
       .moving_ends = true,
       .no_wind_up = true,
       .programs = true,
       .zones = true},
      {.name = "bspline",
       .label = "quintic B-spline (C4)",
       .summary = "C4 quintic B-spline through the waypoints; knot intervals optimised",
       .jerk_limited = true,
       .make = [](Input in) { return std::make_unique<BSpline>(in); }},
      {.name = "stop",
       .label = "stop at every waypoint",
       .summary = "time-optimal jerk-limited rest-to-rest through every waypoint (baseline)",
       .own_solver = true,
       .synchronized_only = true,
       .jerk_limited = true,
       .make = [](Input in) { return std::make_unique<Stop>(std::move(in)); },
       .no_wind_up = true,
       .programs = true},
      {.name = "topp",
       .label = "TOPP (time-optimal on the spline path, torque)",
       .summary = "time-optimal timing of the C2 spline path by reachability, velocity/acceleration/torque, certified",
       .own_solver = true,
       .synchronized_only = true,
       .make = [](Input in) { return std::make_unique<Topp>(std::move(in)); }},
  };
  return r;
}

}  // namespace armtraj::scheme

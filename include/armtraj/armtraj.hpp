#pragma once
/// @file armtraj.hpp
/// The public API in one include. A ten-minute tour (examples/plan.cpp plans the paper task in ~20 lines):
///
///   robot::Robot            a serial arm (DH), robot::paper_robot(); io::load_robot(path)
///   robot::Kinematics       forward kinematics, Jacobian; analytic_ik / numeric_ik (robot/inverse_kinematics.hpp)
///   robot::Dynamics         inverse dynamics, mass matrix, gravity [N·m]; plan::certify_torque over a trajectory
///   plan::Task              the problem: robot, waypoints, limits, method, optimizers, seed — validate() names
///                           the bad field; plan::paper_task(); io::load_task(path)
///   plan::run_plan(task)    the algorithm: PlanOutput with one MethodResult per optimizer (or per scheme with its
///                           own solver): trajectory, segment times, exact peaks, certified optimum interval, gap
///   trajectory::Trajectory  sample(period) → t, q, q̇, q̈ per joint; exact_peaks()
///   io::write_plan          CSV, ROS YAML, summary.json, plots, the viewer page into a results folder
///   io::viewer_page         the self-contained 3-D viewer page of a scene document (io/viewer.hpp)
///   online::Generator       re-plans from the moving arm in one control cycle: set_target(waypoints, end state),
///                           update(current state) → next setpoint (no allocation, no exception)
///   scheme::schemes()       the trajectory schemes (spline353, smooth, bspline; add_scheme for your own)
///   optim::optimizers()     the metaheuristics (gkso, pso, ipso; add_optimizer for your own)
///   InputError              bad input (message names the field); OutputError: a result could not be written
///
/// Units: SI throughout (REP 103): rad, rad/s, rad/s², rad/s³, s; lengths in m (prismatic joints: m, m/s, m/s²,
/// m/s³).
#include "armtraj/cell/clearance.hpp"
#include "armtraj/error.hpp"
#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/output_folder.hpp"
#include "armtraj/io/results.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/viewer.hpp"
#include "armtraj/online/generator.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/plan/torque.hpp"
#include "armtraj/robot/dynamics.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/robot/robot.hpp"
#include "armtraj/scheme/scheme.hpp"
#include "armtraj/trajectory/trajectory.hpp"
#include "armtraj/version.hpp"

find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)

# One executable per module; each test case registered with ctest.
function(armtraj_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE armtraj::armtraj GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json
                        yaml-cpp
                        ${orocos_kdl_LIBRARIES})
  target_include_directories(${name} PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${ARMTRAJ_WARNINGS} -Wno-conversion)
  target_compile_definitions(${name} PRIVATE
    ARMTRAJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMTRAJ_CLI="$<TARGET_FILE:armtraj_cli>"
    ARMTRAJ_SANITIZED=$<BOOL:${ARMTRAJ_SANITIZE}>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

include(GoogleTest)
armtraj_test(test_robot robot/test_robot_file.cpp robot/test_kinematics.cpp robot/test_inverse_kinematics.cpp
             robot/test_workspace.cpp robot/test_dynamics.cpp)
target_link_libraries(test_robot PRIVATE urdfdom::urdfdom_model)  # the KDL dynamics oracle reads the URDF itself
armtraj_test(test_trajectory trajectory/test_polynomial.cpp trajectory/test_spline353.cpp trajectory/test_multipoint.cpp
             trajectory/test_objective.cpp trajectory/test_trajectory.cpp trajectory/test_scurve.cpp
             trajectory/test_jerk_profile.cpp)
armtraj_test(test_optim optim/test_optimizers.cpp optim/test_certify.cpp optim/test_paper_task.cpp
             optim/test_minimax.cpp)
armtraj_test(test_cli apps/test_cli.cpp apps/test_safety.cpp apps/test_golden.cpp apps/test_any_size.cpp
             apps/test_urdf_cli.cpp apps/test_robustness.cpp apps/test_cell_cli.cpp apps/test_program_cli.cpp)
add_dependencies(test_cli armtraj_cli)
armtraj_test(test_plan plan/test_planner.cpp plan/test_cell_task.cpp plan/test_lin_move.cpp plan/test_program.cpp
             plan/test_torque.cpp plan/test_velocity_bound.cpp)
armtraj_test(test_util util/test_parallel.cpp)
armtraj_test(test_geometry geometry/test_distance.cpp)
armtraj_test(test_cell cell/test_clearance.cpp)
armtraj_test(test_experiment experiment/test_experiment.cpp)
armtraj_test(test_scheme scheme/test_bspline.cpp scheme/test_registry.cpp scheme/test_stop.cpp scheme/test_smooth.cpp
             scheme/test_topp.cpp)
armtraj_test(test_io io/test_parsers.cpp io/test_urdf_file.cpp io/test_writers.cpp io/test_viewer.cpp
             io/test_output_folder.cpp)
target_link_libraries(test_io PRIVATE urdfdom::urdfdom_model)  # the KDL oracle reads the URDF itself

# The C++ example plans the paper task with every scheme (the cycles it prints are checked by their form).
add_test(NAME Example.PlanPaperTask COMMAND armtraj_example_plan)
set_tests_properties(Example.PlanPaperTask PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "spline353  cycle 7\\.[0-9]+ s.*within limits: yes.*bspline    cycle 3\\.[0-9]+ s"
  FAIL_REGULAR_EXPRESSION "within limits: no")

# The example URDFs are exactly what their generator writes from the published DH tables.
find_program(ARMTRAJ_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ARMTRAJ_PYTHON3)
  add_test(NAME Example.UrdfFilesMatchTheirGenerator
           COMMAND ${ARMTRAJ_PYTHON3} ${PROJECT_SOURCE_DIR}/examples/robots/dh_to_urdf.py --check)
endif()

# find_package(armtraj) from an installed tree (release build only: a sanitized library needs sanitized consumers)
if(NOT ARMTRAJ_SANITIZE)
  add_test(NAME Install.FindPackageAndLink
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
  set_tests_properties(Install.FindPackageAndLink PROPERTIES TIMEOUT 1500 DEPENDS "")
endif()

# The signal and concurrency loops on results folders, short (`make soak` runs 1,000 signals and 200 race rounds).
if(NOT ARMTRAJ_SANITIZE)
  add_test(NAME Soak.OutputFoldersShort
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soak/output_folders.sh 40 10 $<TARGET_FILE:armtraj_cli>)
  set_tests_properties(Soak.OutputFoldersShort PROPERTIES TIMEOUT 900)
endif()

# The long run of the torque study over every method (`make soak`, not a ctest).
add_executable(armtraj_soak_torque soak/torque_soak.cpp)
target_link_libraries(armtraj_soak_torque PRIVATE armtraj::armtraj fmt::fmt)
target_include_directories(armtraj_soak_torque PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(armtraj_soak_torque PRIVATE ${ARMTRAJ_WARNINGS} -Wno-conversion)
target_compile_definitions(armtraj_soak_torque PRIVATE ARMTRAJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The long run of the state-to-state solver (`make soak`, not a ctest).
add_executable(armtraj_soak_jerk soak/jerk_profile_soak.cpp)
target_link_libraries(armtraj_soak_jerk PRIVATE armtraj::armtraj fmt::fmt)
target_include_directories(armtraj_soak_jerk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(armtraj_soak_jerk PRIVATE ${ARMTRAJ_WARNINGS} -Wno-conversion)

# The viewer page in headless Chromium (DevTools protocol over a pipe, no network): release build only, it plans the
# paper task with the program and drives the page it wrote.
find_program(ARMTRAJ_CHROMIUM NAMES chromium PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ARMTRAJ_SANITIZE AND ARMTRAJ_PYTHON3 AND ARMTRAJ_CHROMIUM)
  add_test(NAME Viewer.BrowserShowsTheArmAndItsPlots
           COMMAND ${ARMTRAJ_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.py $<TARGET_FILE:armtraj_cli>
                   ${ARMTRAJ_CHROMIUM})
  set_tests_properties(Viewer.BrowserShowsTheArmAndItsPlots PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;ARMTRAJ_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
elseif(NOT ARMTRAJ_SANITIZE)
  message(WARNING "armtraj: chromium not found: no browser test of the viewer (apt-get install chromium)")
endif()

armtraj_test(test_online online/test_brake.cpp online/test_generator.cpp)

# The long run of the online generator (`make soak`, not a ctest).
add_executable(armtraj_soak_online soak/online_soak.cpp)
target_link_libraries(armtraj_soak_online PRIVATE armtraj::armtraj fmt::fmt)
target_include_directories(armtraj_soak_online PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(armtraj_soak_online PRIVATE ${ARMTRAJ_WARNINGS} -Wno-conversion)

# The long run of the state-to-state solver's optimality against the brute force (`make soak`, not a ctest).
add_executable(armtraj_soak_optimality soak/optimality_soak.cpp)
target_link_libraries(armtraj_soak_optimality PRIVATE armtraj::armtraj fmt::fmt)
target_include_directories(armtraj_soak_optimality PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(armtraj_soak_optimality PRIVATE ${ARMTRAJ_WARNINGS} -Wno-conversion)

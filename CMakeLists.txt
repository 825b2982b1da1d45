cmake_minimum_required(VERSION 3.25)
project(armtraj VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Time-optimal smooth joint trajectories for industrial robot arms")

# The standard is a usage requirement of the library (target_compile_features below), exported with it; these only
# set the project's own default.
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

option(ARMTRAJ_WERROR "Treat warnings as errors" OFF)
option(ARMTRAJ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests, benchmarks and examples only when armtraj is the top-level project (not in a consumer's add_subdirectory).
option(ARMTRAJ_BUILD_TESTS "Build the test suite (needs GTest and Orocos KDL)" ${PROJECT_IS_TOP_LEVEL})
option(ARMTRAJ_BUILD_BENCH "Build the Google Benchmark program" ${PROJECT_IS_TOP_LEVEL})
option(ARMTRAJ_BUILD_EXAMPLES "Build the C++ examples" ${PROJECT_IS_TOP_LEVEL})
option(ARMTRAJ_BUILD_APPS "Build the armtraj command-line program" ON)
option(ARMTRAJ_FUZZ "Build the libFuzzer harnesses (clang; instruments everything with ASan+UBSan)" OFF)
option(ARMTRAJ_PYTHON "Build the Python module when pybind11 is found (not in sanitizer or fuzz builds)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(urdfdom REQUIRED)  # URDF robots (io/urdf_file); brings console_bridge, links tinyxml
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARMTRAJ_TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # io/urdf_file reads the XML outline itself
find_package(fcl 0.7 REQUIRED)  # distances between the robot's links and the cell (geometry/distance)
find_package(assimp REQUIRED)   # meshes: STL, OBJ, DAE (io/mesh_file)
find_package(Boost 1.74 REQUIRED)  # header-only: Interval (robot/dynamics), static_vector (trajectory/jerk_profile)
find_package(ompl 1.5 REQUIRED)  # via points around obstacles (cell/via_points)
pkg_check_modules(ARMTRAJ_CLP REQUIRED IMPORTED_TARGET clp)  # linear programs (optim/minimax)
# Linked as -lompl (Debian's libompl.so, on the default library path; it links its Boost libraries itself): the
# exported link interface keeps no absolute path, and OMPL_LIBRARIES would name Boost's development files too.

set(ARMTRAJ_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ARMTRAJ_WERROR)
  list(APPEND ARMTRAJ_WARNINGS -Werror)
endif()
if(ARMTRAJ_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(ARMTRAJ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/armtraj/version.hpp @ONLY)
# The paper's published tables, embedded so the experiment report does not depend on the source tree.
file(READ data/paper_tables.json ARMTRAJ_PAPER_TABLES_JSON)
configure_file(cmake/paper_tables.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/armtraj/paper_tables.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/paper_tables.json)

file(GLOB_RECURSE ARMTRAJ_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(armtraj ${ARMTRAJ_SOURCES})  # static by default; shared with -DBUILD_SHARED_LIBS=ON
add_library(armtraj::armtraj ALIAS armtraj)
target_compile_features(armtraj PUBLIC cxx_std_20)
target_include_directories(armtraj PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_include_directories(armtraj PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(armtraj SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
set_target_properties(armtraj PROPERTIES POSITION_INDEPENDENT_CODE ON  # also linked into the Python module
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(armtraj PUBLIC Eigen3::Eigen Boost::headers  # static_vector in trajectory/jerk_profile.hpp
                      PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json Threads::Threads urdfdom::urdfdom_model
                              ${console_bridge_LIBRARIES} PkgConfig::ARMTRAJ_TINYXML fcl assimp::assimp
                              ompl PkgConfig::ARMTRAJ_CLP)
target_compile_options(armtraj PRIVATE ${ARMTRAJ_WARNINGS})
# The viewer page's files (io/viewer): our page, three.js r111 with its orbit controls (Debian libjs-three) and
# Chart.js 3 (libjs-chart.js), embedded as byte arrays so the program writes a self-contained page without them.
set(ARMTRAJ_JS /usr/share/javascript CACHE PATH "Debian's JavaScript libraries (libjs-three, libjs-chart.js)")
set(ARMTRAJ_VIEWER_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/src/io/viewer)
set(ARMTRAJ_VIEWER_FILES ${ARMTRAJ_VIEWER_PAGE}/head.html ${ARMTRAJ_VIEWER_PAGE}/page.html
    ${ARMTRAJ_VIEWER_PAGE}/page.css ${ARMTRAJ_VIEWER_PAGE}/page.js ${ARMTRAJ_JS}/three/three.min.js
    ${ARMTRAJ_JS}/three/examples/js/controls/OrbitControls.js ${ARMTRAJ_JS}/chart.js/chart.min.js
    ${ARMTRAJ_VIEWER_PAGE}/report.html ${ARMTRAJ_VIEWER_PAGE}/report.js)
foreach(f IN LISTS ARMTRAJ_VIEWER_FILES)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "armtraj: ${f} not found (apt-get install libjs-three libjs-chart.js)")
  endif()
endforeach()
set(ARMTRAJ_VIEWER_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.cpp)
add_custom_command(OUTPUT ${ARMTRAJ_VIEWER_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARMTRAJ_VIEWER_ASSETS}
          "-DNAMES=head_html;page_html;page_css;page_js;three_js;orbit_js;chart_js;report_html;report_js"
          "-DFILES=${ARMTRAJ_VIEWER_FILES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${ARMTRAJ_VIEWER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake VERBATIM
  COMMENT "Embedding the viewer page's files")
target_sources(armtraj PRIVATE ${ARMTRAJ_VIEWER_ASSETS})

if(ARMTRAJ_BUILD_TESTS)
  enable_testing()  # before the folders that add tests (python/)
endif()
if(ARMTRAJ_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ARMTRAJ_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ARMTRAJ_PYTHON AND NOT ARMTRAJ_SANITIZE AND NOT ARMTRAJ_FUZZ)
  # Debian's python3 (its numpy, pytest and pybind11), not another interpreter first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_FOUND)
    include(GNUInstallDirs)
    set(ARMTRAJ_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
        "where `cmake --install` puts the armtraj Python package")
    add_subdirectory(python)
  else()
    message(STATUS "armtraj: pybind11 or Python 3 not found: no Python module (apt-get install pybind11-dev)")
  endif()
endif()
if(ARMTRAJ_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ARMTRAJ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARMTRAJ_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# ---- install + export: find_package(armtraj) gives armtraj::armtraj ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS armtraj EXPORT armtrajTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/armtraj DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/armtraj/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/armtraj)
install(EXPORT armtrajTargets NAMESPACE armtraj:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armtraj)
configure_package_config_file(cmake/armtrajConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/armtrajConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armtraj)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/armtrajConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/armtrajConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/armtrajConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armtraj)

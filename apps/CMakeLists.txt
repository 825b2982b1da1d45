# The command line: flag definitions and value parsers (also driven by the fuzzer), and the program.
add_library(armtraj_cli_args STATIC cli.cpp)
target_include_directories(armtraj_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armtraj_cli_args PUBLIC armtraj::armtraj CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
target_compile_options(armtraj_cli_args PRIVATE ${ARMTRAJ_WARNINGS})

add_executable(armtraj_cli armtraj.cpp)
set_target_properties(armtraj_cli PROPERTIES OUTPUT_NAME armtraj)
target_link_libraries(armtraj_cli PRIVATE armtraj_cli_args armtraj::armtraj CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)
target_compile_options(armtraj_cli PRIVATE ${ARMTRAJ_WARNINGS})
install(TARGETS armtraj_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

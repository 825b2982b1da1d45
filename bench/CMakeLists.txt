add_executable(armtraj_bench bench.cpp)
target_link_libraries(armtraj_bench PRIVATE armtraj::armtraj benchmark::benchmark)
target_compile_options(armtraj_bench PRIVATE ${ARMTRAJ_WARNINGS})
target_compile_definitions(armtraj_bench PRIVATE ARMTRAJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

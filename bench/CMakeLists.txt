add_executable(armtraj_bench bench.cpp)
target_link_libraries(armtraj_bench PRIVATE armtraj::armtraj benchmark::benchmark)
target_compile_options(armtraj_bench PRIVATE ${ARMTRAJ_WARNINGS})

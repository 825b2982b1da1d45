# The C++ examples, built with the project and run by the tests.
add_executable(armtraj_example_plan plan.cpp)
target_link_libraries(armtraj_example_plan PRIVATE armtraj::armtraj)
target_compile_options(armtraj_example_plan PRIVATE ${ARMTRAJ_WARNINGS})

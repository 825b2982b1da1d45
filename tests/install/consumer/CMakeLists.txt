# A downstream project: finds the installed armtraj and links armtraj::armtraj.
cmake_minimum_required(VERSION 3.25)
project(armtraj_consumer LANGUAGES CXX)
# No CMAKE_CXX_STANDARD: the imported target carries cxx_std_20.
find_package(armtraj 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE armtraj::armtraj)

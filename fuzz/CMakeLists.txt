# libFuzzer harnesses (clang only): configured by the `fuzz` preset, which instruments the library too.
foreach(h task_file robot_file urdf_file cli_flags cell_file viewer_scene online)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE armtraj::armtraj armtraj_cli_args)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
endforeach()

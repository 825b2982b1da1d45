# ctest script: install the built project into a scratch prefix, build a consumer with find_package(armtraj) — which
# sets no C++ standard of its own: the imported target carries cxx_std_20 — and run it; then the same with a shared
# library build (-DBUILD_SHARED_LIBS=ON, the library alone). The exported targets hold no absolute library paths.
set(scratch "${BUILD_DIR}/install-check")
file(REMOVE_RECURSE "${scratch}")

function(run_steps)
  foreach(step ${ARGN})
    string(REPLACE "|" ";" cmd "${step}")
    execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "step failed (${rc}): ${cmd}\n${out}\n${err}")
    endif()
  endforeach()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# Builds and runs the consumer against the installation in `prefix`; checks what it printed and the export file.
function(check_consumer prefix)
  run_steps("${CMAKE_COMMAND}|-S|${SOURCE_DIR}/tests/install/consumer|-B|${prefix}/build|-DCMAKE_PREFIX_PATH=${prefix}/usr|-DCMAKE_BUILD_TYPE=Release"
            "${CMAKE_COMMAND}|--build|${prefix}/build" "${prefix}/build/consumer")
  if(NOT out MATCHES "^4\\.31")
    message(FATAL_ERROR "consumer printed '${out}', expected the certified optimum of joint 1 (4.315…)")
  endif()
  file(GLOB exports "${prefix}/usr/lib*/cmake/armtraj/armtrajTargets*.cmake" "${prefix}/usr/lib/*/cmake/armtraj/armtrajTargets*.cmake")
  foreach(f ${exports})
    file(READ "${f}" text)
    string(REPLACE "\${_IMPORT_PREFIX}" "" text "${text}")
    if(text MATCHES "INTERFACE_LINK_LIBRARIES \"[^\"]*/[^\"]*\\.(so|a)")
      message(FATAL_ERROR "${f}: an absolute library path in the exported link interface")
    endif()
  endforeach()
  message(STATUS "installed armtraj found and linked (${prefix}): ${out}")
endfunction()

run_steps("${CMAKE_COMMAND}|--install|${BUILD_DIR}|--prefix|${scratch}/static/usr")
check_consumer("${scratch}/static")

set(shared "${scratch}/shared-build")
run_steps("${CMAKE_COMMAND}|-S|${SOURCE_DIR}|-B|${shared}|-DCMAKE_BUILD_TYPE=Release|-DBUILD_SHARED_LIBS=ON|-DARMTRAJ_BUILD_TESTS=OFF|-DARMTRAJ_BUILD_BENCH=OFF|-DARMTRAJ_BUILD_EXAMPLES=OFF|-DARMTRAJ_BUILD_APPS=OFF|-DARMTRAJ_PYTHON=OFF"
          "${CMAKE_COMMAND}|--build|${shared}|-j2"
          "${CMAKE_COMMAND}|--install|${shared}|--prefix|${scratch}/shared/usr")
file(GLOB sonames "${scratch}/shared/usr/lib*/libarmtraj.so.*" "${scratch}/shared/usr/lib/*/libarmtraj.so.*")
if(NOT sonames MATCHES "libarmtraj\\.so\\.0\\.1")
  message(FATAL_ERROR "shared build: no versioned libarmtraj.so.0.1 installed (${sonames})")
endif()
check_consumer("${scratch}/shared")

# ctest script: install the built project into a scratch prefix, build a consumer with
# find_package(armtraj), and run it.
set(prefix "${BUILD_DIR}/install-check")
file(REMOVE_RECURSE "${prefix}")
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}/usr"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/tests/install/consumer;-B;${prefix}/build;-DCMAKE_PREFIX_PATH=${prefix}/usr;-DCMAKE_BUILD_TYPE=Release"
    "${CMAKE_COMMAND};--build;${prefix}/build"
    "${prefix}/build/consumer")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
if(NOT out MATCHES "^4\\.31")
  message(FATAL_ERROR "consumer printed '${out}', expected the certified optimum of joint 1 (4.315…)")
endif()
message(STATUS "installed armtraj found and linked: ${out}")

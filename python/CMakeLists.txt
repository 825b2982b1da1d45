# The Python module armtraj (pybind11): a package folder armtraj/ in the build tree with the extension _armtraj, the
# pure-Python front (__init__.py) and the type stubs. Tests: pytest through ctest (python/tests).
pybind11_add_module(_armtraj NO_EXTRAS src/module.cpp src/errors.cpp src/robot.cpp src/task.cpp src/plan.cpp
                    src/optim.cpp src/online.cpp)
target_link_libraries(_armtraj PRIVATE armtraj::armtraj)
target_compile_options(_armtraj PRIVATE ${ARMTRAJ_WARNINGS} -Wno-shadow)
set(ARMTRAJ_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/armtraj)
set_target_properties(_armtraj PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARMTRAJ_PYTHON_PACKAGE})
set(ARMTRAJ_PYTHON_FILES __init__.py __init__.pyi optim.py optim.pyi py.typed)
foreach(f ${ARMTRAJ_PYTHON_FILES})
  configure_file(armtraj/${f} ${ARMTRAJ_PYTHON_PACKAGE}/${f} COPYONLY)
endforeach()
install(TARGETS _armtraj LIBRARY DESTINATION ${ARMTRAJ_PYTHON_INSTALL_DIR}/armtraj)
list(TRANSFORM ARMTRAJ_PYTHON_FILES PREPEND armtraj/)
install(FILES ${ARMTRAJ_PYTHON_FILES} DESTINATION ${ARMTRAJ_PYTHON_INSTALL_DIR}/armtraj)

if(ARMTRAJ_BUILD_TESTS)
  add_test(NAME Python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "ARMTRAJ_CLI=$<TARGET_FILE:armtraj_cli>"
          "ARMTRAJ_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")  # nothing written to the tree
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 900 ENVIRONMENT "${env}")
endif()

# ctest -P script: install the build into a fresh prefix, build the consumer
# project against it with find_package(PhysCam), run it, and import physcam
# with Debian's Python from that prefix, outside the build tree.
foreach (var BUILD_DIR SOURCE_DIR WORK_DIR PYTHON PYTHON_DESTINATION)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif ()
endforeach ()
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${ARGN}\n${out}${err}")
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif ()
endfunction ()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (f
    "lib/cmake/PhysCam/PhysCamConfig.cmake"
    "include/physcam/vtkInteractorStylePhysicalCamera.h"
    "include/physcam/PhysCamModel.h"
    "${PYTHON_DESTINATION}/physcam/__init__.py")
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif ()
endforeach ()
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
run("${CMAKE_COMMAND}" -E env "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
  "${PYTHON}" -c "import physcam, os; print(physcam.__file__); \
assert physcam.__file__.startswith('${prefix}'); \
s = physcam.vtkInteractorStylePhysicalCamera(); \
assert s.GetParameters().ApplyPreset('walk')"
  WORKING_DIRECTORY "${WORK_DIR}")

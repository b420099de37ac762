# ctest -P script: install the build into a fresh prefix, build the consumer
# project against it with find_package(PhysCam), run it, and import physcam
# with Debian's Python from that prefix, outside the build tree; run the
# installed walkthroughs (C++ and Python) on their installed data.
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
# Every header the installed module properties name is installed.
file(GLOB properties "${prefix}/lib/cmake/PhysCam/*-vtk-module-properties.cmake")
if (NOT properties)
  message(FATAL_ERROR "the install lacks the VTK module properties")
endif ()
file(READ "${properties}" text)
string(REGEX MATCHALL "[$]{_vtk_module_import_prefix}/[^;\"]+[.]h" named "${text}")
if (NOT named)
  message(FATAL_ERROR "the module properties name no headers")
endif ()
foreach (header IN LISTS named)
  string(REPLACE "\${_vtk_module_import_prefix}" "${prefix}" path "${header}")
  if (NOT EXISTS "${path}")
    message(FATAL_ERROR "the module properties name ${header}, which the install lacks")
  endif ()
endforeach ()
foreach (f
    "lib/cmake/PhysCam/PhysCamConfig.cmake"
    "include/physcam/vtkInteractorStylePhysicalCamera.h"
    "include/physcam/PhysCamModel.h"
    "${PYTHON_DESTINATION}/physcam/__init__.py")
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif ()
endforeach ()
# Both orders of find_package: PhysCam first, and VTK first (whose
# VTK_LIBRARIES the application links).
foreach (order IN ITEMS OFF ON)
  run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build-${order}" -G Ninja
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release "-DPHYSCAM_FIND_VTK_FIRST=${order}")
  run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build-${order}")
  run("${WORK_DIR}/build-${order}/consumer")
endforeach ()
run("${CMAKE_COMMAND}" -E env "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
  "${PYTHON}" -c "import physcam, os; print(physcam.__file__); \
assert physcam.__file__.startswith('${prefix}'); \
s = physcam.vtkInteractorStylePhysicalCamera(); \
assert s.GetParameters().ApplyPreset('walk')"
  WORKING_DIRECTORY "${WORK_DIR}")

# The installed walkthrough finds its data next to it (share/physcam/Data),
# outside the source tree, and so does the installed Python walkthrough.
foreach (f "bin/physcam-walkthrough" "bin/physcam-make-data" "share/physcam/Data/building.vtp"
    "share/physcam/Data/sessions/building-tour.txt"
    "share/physcam/Examples/Walkthrough/walkthrough.py")
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif ()
endforeach ()
file(WRITE "${WORK_DIR}/short.txt" "physcam-session 1\n0 0 0 -1 0 0 0 0\n1 0 0 0 0 0 0 0\n")
run("${CMAKE_COMMAND}" -E env --unset=PHYSCAM_DATA_DIR "${prefix}/bin/physcam-walkthrough"
  --headless --no-video --size 96x64 --frame-rate 1 --coast 0 --replay "${WORK_DIR}/short.txt"
  --output "${WORK_DIR}/frames")
if (NOT EXISTS "${WORK_DIR}/frames/frame-0001.png")
  message(FATAL_ERROR "the installed walkthrough wrote no frames")
endif ()
run("${CMAKE_COMMAND}" -E env --unset=PHYSCAM_DATA_DIR "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
  "${PYTHON}" "${prefix}/share/physcam/Examples/Walkthrough/walkthrough.py" --headless "${WORK_DIR}/py"
  --replay "${WORK_DIR}/short.txt" --frame-rate 1 --size 96x64)

# The C++ example, as a user copies it: the installed folder, built on its
# own against the install, and run in a window for a second.
set(example "${prefix}/share/physcam/Examples/Cxx/PhysicalCamera")
if (NOT EXISTS "${example}/CMakeLists.txt")
  message(FATAL_ERROR "the install lacks the C++ example")
endif ()
run("${CMAKE_COMMAND}" -S "${example}" -B "${WORK_DIR}/example" -G Ninja
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/example")
execute_process(COMMAND "${WORK_DIR}/example/PhysicalCamera" --seconds 1
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "the C++ example: ${out}${err}")
if (NOT result EQUAL 0 OR NOT out MATCHES "PhysicalCamera: closed")
  message(FATAL_ERROR "the C++ example failed (${result})")
endif ()

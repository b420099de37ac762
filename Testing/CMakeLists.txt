find_package(GTest REQUIRED)
include(GoogleTest)

# The physics core: plain C++, no VTK include, no window.
add_executable(PhysCamCoreTests
  Core/TestPhysicsChecks.cxx
  Core/TestModel.cxx
  Core/TestSoak.cxx)
target_link_libraries(PhysCamCoreTests PRIVATE PhysCam::Interactor GTest::gtest_main)
target_compile_options(PhysCamCoreTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
gtest_discover_tests(PhysCamCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# The device protocols and the input pipeline: plain C++, no device needed.
add_executable(PhysCamDeviceProtocolTests Devices/TestProtocols.cxx)
target_link_libraries(PhysCamDeviceProtocolTests PRIVATE PhysCamDeviceProtocols GTest::gtest_main)
gtest_discover_tests(PhysCamDeviceProtocolTests TEST_PREFIX "devices." DISCOVERY_TIMEOUT 60)

# vtkSpaceballDevice and its backends: a hidapi seam, devices on
# pseudo-terminals, record and replay.
add_executable(PhysCamDeviceTests Devices/TestDevices.cxx)
target_include_directories(PhysCamDeviceTests PRIVATE "${PROJECT_SOURCE_DIR}/Devices")
target_link_libraries(PhysCamDeviceTests PRIVATE
  PhysCam::Devices PhysCam::Interactor PhysCamDeviceProtocols VTK::RenderingCore util
  GTest::gtest_main)
target_compile_definitions(PhysCamDeviceTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Temporary")
gtest_discover_tests(PhysCamDeviceTests TEST_PREFIX "devices." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)

# The VTK adapters, without a window.
set(PHYSCAM_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${PHYSCAM_TEST_OUTPUT_DIR}")

add_executable(PhysCamVtkTests
  Vtk/TestParameters.cxx
  Vtk/TestStyle.cxx
  Vtk/TestFields.cxx)
target_link_libraries(PhysCamVtkTests PRIVATE
  PhysCam::Interactor VTK::FiltersSources VTK::RenderingCore VTK::CommonDataModel
  GTest::gtest_main)
target_compile_definitions(PhysCamVtkTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${PHYSCAM_TEST_OUTPUT_DIR}")
gtest_discover_tests(PhysCamVtkTests TEST_PREFIX "vtk." DISCOVERY_TIMEOUT 60)

# Image regression tests and the real-time path: they need an X display
# (xvfb-run -a); the README's test command provides one.
add_executable(PhysCamImageTests Vtk/TestStyleImages.cxx)
target_include_directories(PhysCamImageTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Examples/Common" "${CMAKE_CURRENT_SOURCE_DIR}/Devices")
target_link_libraries(PhysCamImageTests PRIVATE
  PhysCam::Interactor PhysCam::Devices PhysCamDeviceProtocols util VTK::FiltersSources VTK::FiltersCore VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle VTK::TestingRendering VTK::IOImage
  GTest::gtest_main)
target_compile_definitions(PhysCamImageTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${PHYSCAM_TEST_OUTPUT_DIR}"
  PHYSCAM_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Baselines")
vtk_module_autoinit(TARGETS PhysCamImageTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
gtest_discover_tests(PhysCamImageTests TEST_PREFIX "image." DISCOVERY_TIMEOUT 60)

# Python: the wrapped API from the build tree.
if (PHYSCAM_WRAP_PYTHON)
  add_test(NAME python.physcam
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  set_tests_properties(python.physcam PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}")
endif ()

# An application built against the installed tree, and Python from the prefix.
add_test(NAME install.consumer
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Consumer"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer"
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DPYTHON_DESTINATION=${PHYSCAM_PYTHON_DESTINATION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/RunConsumer.cmake")
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)

# Benchmarks (Google Benchmark); run by hand or by the benchmark command.
if (PHYSCAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(PhysCamBenchmarks
    Benchmarks/BenchPhysCam.cxx Benchmarks/BenchFields.cxx Benchmarks/BenchDevices.cxx)
  # The fields benchmark samples through the module's private image adapter.
  target_include_directories(PhysCamBenchmarks PRIVATE
    "${PROJECT_SOURCE_DIR}/Examples/Common" "${PROJECT_SOURCE_DIR}/Interactor")
  target_link_libraries(PhysCamBenchmarks PRIVATE
    PhysCam::Interactor VTK::FiltersSources VTK::FiltersCore VTK::InteractionStyle
    VTK::RenderingCore VTK::CommonDataModel PhysCamDeviceProtocols benchmark::benchmark)
  vtk_module_autoinit(TARGETS PhysCamBenchmarks MODULES VTK::InteractionStyle)
  # A smoke run of the quick ones, so that the suite notices a broken
  # benchmark; no timing is judged.
  add_test(NAME bench.smoke
    COMMAND PhysCamBenchmarks --benchmark_min_time=0.001
      "--benchmark_filter=ModelStep|StyleTick|AndPipeline|/128$|ProximityField128/10000|ImplicitDistance16Scaled/10000")
endif ()

# The examples run headless and produce their images.
add_test(NAME example.walkthrough.headless
  COMMAND physcam-walkthrough --headless --size 320x240
    --output "${CMAKE_CURRENT_BINARY_DIR}/walkthrough-frames")
# The fixed step makes the tour's end the same on every run: walked 10.5 m down the corridor.
set_tests_properties(example.walkthrough.headless PROPERTIES
  PASS_REGULAR_EXPRESSION "21 frames of 10.0 s .*camera at 0.15 1.70 -10.99")
# What it refuses: a clear message and a non-zero exit.
function (physcam_expect_failure name expect)
  add_test(NAME example.walkthrough.refuses.${name}
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=$<TARGET_FILE:physcam-walkthrough>;--headless;${ARGN}"
      "-DEXPECT=${expect}" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
endfunction ()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not-a-scene.vtp" "this is not VTK XML\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/scene.xyz" "1 2 3\n")
physcam_expect_failure(missing-file "cannot open .*no such file"
  "${CMAKE_CURRENT_BINARY_DIR}/no-such-file.vtp")
physcam_expect_failure(unreadable-file "holds no geometry"
  "${CMAKE_CURRENT_BINARY_DIR}/not-a-scene.vtp")
physcam_expect_failure(unknown-format "not a format this program reads"
  "${CMAKE_CURRENT_BINARY_DIR}/scene.xyz")
physcam_expect_failure(unknown-preset "unknown preset 'warp'" --preset warp)
physcam_expect_failure(bad-size "--size takes WxH" --size 12)
physcam_expect_failure(unwritable-output "cannot create the folder"
  --output /proc/no-such-folder/frames)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/bad-session.txt" "physcam-session 1\n0 0 0 7 0 0 0 0\n")
physcam_expect_failure(bad-session "line 2: axis 2"
  --replay "${CMAKE_CURRENT_BINARY_DIR}/bad-session.txt")
# A recorded session drives the headless walkthrough.
add_test(NAME example.walkthrough.replay
  COMMAND physcam-walkthrough --headless --size 320x240
    --replay "${PROJECT_SOURCE_DIR}/Data/sessions/corridor-walk.txt"
    --output "${CMAKE_CURRENT_BINARY_DIR}/walkthrough-replay")
set_tests_properties(example.walkthrough.replay PROPERTIES
  PASS_REGULAR_EXPRESSION "21 frames of 10.0 s .*camera at -0.42 1.70 -9.42")
if (PHYSCAM_WRAP_PYTHON)
  add_test(NAME example.python.headless
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/physical_camera.py"
      "${CMAKE_CURRENT_BINARY_DIR}/physical_camera.png")
  set_tests_properties(example.python.headless PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}"
    PASS_REGULAR_EXPRESSION "view written to")
endif ()

# libFuzzer (Debian's clang): the kept corpus replayed, and a short fuzzing
# run of each decoder; scripts/fuzz SECONDS fuzzes longer.
find_program(PHYSCAM_CLANGXX NAMES clang++ clang++-14)
if (PHYSCAM_CLANGXX)
  add_test(NAME fuzz.replay-corpus COMMAND "${PROJECT_SOURCE_DIR}/scripts/fuzz" --replay --ci)
  add_test(NAME fuzz.short COMMAND "${PROJECT_SOURCE_DIR}/scripts/fuzz" 5 --ci)
  set_tests_properties(fuzz.replay-corpus fuzz.short PROPERTIES
    ENVIRONMENT "PHYSCAM_FUZZ_OUT=${CMAKE_CURRENT_BINARY_DIR}/fuzz" TIMEOUT 300 RUN_SERIAL ON)
endif ()

# A fast subset of scripts/sanitize: the core and device tests under
# AddressSanitizer and UndefinedBehaviorSanitizer, in a build of their own.
add_test(NAME sanitize.quick COMMAND "${PROJECT_SOURCE_DIR}/scripts/sanitize" --quick)
set_tests_properties(sanitize.quick PROPERTIES
  ENVIRONMENT "PHYSCAM_SANITIZE_DIR=${CMAKE_CURRENT_BINARY_DIR}"
  TIMEOUT 1500 RUN_SERIAL ON)

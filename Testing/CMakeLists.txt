find_package(GTest REQUIRED)
include(GoogleTest)

# The helpers and fixtures the tests share: files made hostile, error
# capture, devices played on pseudo-terminals, the corridor scene.
include_directories("${CMAKE_CURRENT_SOURCE_DIR}/Common")

# The physics core: plain C++, no VTK include, no window.
add_executable(PhysCamCoreTests
  Core/TestPhysicsChecks.cxx
  Core/TestModel.cxx
  Core/TestSoak.cxx
  Core/TestBadInput.cxx
  Core/TestKeyTimeline.cxx
  Core/TestServerClock.cxx
  Core/TestParameterFile.cxx
  Core/TestCollision.cxx
  Core/TestSchedule.cxx)
target_link_libraries(PhysCamCoreTests PRIVATE PhysCam::Interactor GTest::gtest_main)
target_compile_options(PhysCamCoreTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
gtest_discover_tests(PhysCamCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# The device protocols and the input pipeline: plain C++, no device needed.
add_executable(PhysCamDeviceProtocolTests Devices/TestProtocols.cxx)
target_link_libraries(PhysCamDeviceProtocolTests PRIVATE PhysCamDeviceProtocols GTest::gtest_main)
gtest_discover_tests(PhysCamDeviceProtocolTests TEST_PREFIX "devices." DISCOVERY_TIMEOUT 60)

# vtkSpaceballDevice and its backends: a hidapi seam, devices on
# pseudo-terminals, record and replay.
add_executable(PhysCamDeviceTests Devices/TestDevices.cxx Devices/TestHidReports.cxx)
target_include_directories(PhysCamDeviceTests PRIVATE "${PROJECT_SOURCE_DIR}/Devices")
target_link_libraries(PhysCamDeviceTests PRIVATE
  PhysCam::Devices PhysCam::Interactor PhysCamDeviceProtocols VTK::RenderingCore util
  GTest::gtest_main)
target_compile_definitions(PhysCamDeviceTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Temporary"
  PHYSCAM_DEVICES_TOOL="$<TARGET_FILE:physcam-devices>")
add_dependencies(PhysCamDeviceTests physcam-devices)
gtest_discover_tests(PhysCamDeviceTests TEST_PREFIX "devices." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)

# HID reports replayed through the HID backend from hidapi's seam, each with
# its time: the desktop's side of the web view's WebHID check.
add_executable(physcam-hid-replay Devices/HidReplay.cxx)
target_include_directories(physcam-hid-replay PRIVATE "${PROJECT_SOURCE_DIR}/Devices"
  "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(physcam-hid-replay PRIVATE
  PhysCam::Devices PhysCam::Interactor PhysCamDeviceProtocols VTK::RenderingCore)

# The VTK adapters, without a window.
set(PHYSCAM_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${PHYSCAM_TEST_OUTPUT_DIR}")

add_executable(PhysCamVtkTests
  Vtk/TestParameters.cxx
  Vtk/TestStyle.cxx
  Vtk/TestFields.cxx
  Vtk/TestBadInput.cxx
  Vtk/TestBody.cxx
  Vtk/TestController.cxx
  Vtk/TestVolumeField.cxx
  Vtk/TestCameraPath.cxx
  Vtk/TestBoundarySurface.cxx)
target_link_libraries(PhysCamVtkTests PRIVATE
  PhysCam::Interactor VTK::FiltersCore VTK::FiltersSources VTK::RenderingCore VTK::CommonDataModel
  VTK::IOImage VTK::IOXML VTK::FiltersCore VTK::RenderingUI GTest::gtest_main)
# The Colin27 T1 image (ch2.nii.gz), from Debian's mricron-data, which the
# test command installs: the MRI the volume checks fly in.
set(PHYSCAM_COLIN27 "/usr/share/mricron/templates/ch2.nii.gz" CACHE FILEPATH
  "The Colin27 T1 image (Debian's mricron-data) for the volume tests and sessions")
target_compile_definitions(PhysCamVtkTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${PHYSCAM_TEST_OUTPUT_DIR}"
  PHYSCAM_COLIN27="${PHYSCAM_COLIN27}")
gtest_discover_tests(PhysCamVtkTests TEST_PREFIX "vtk." DISCOVERY_TIMEOUT 60)

# Image regression tests and the real-time path: they need an X display
# (xvfb-run -a); the README's test command provides one.
add_executable(PhysCamImageTests Vtk/TestStyleImages.cxx Vtk/TestViewImages.cxx)
target_include_directories(PhysCamImageTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Devices")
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
  # The documentation: the front page, every link and citation, the figures
  # the pages quote against the code's.
  add_test(NAME docs.pages
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/Docs")
  set_tests_properties(docs.pages PROPERTIES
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
    "${PROJECT_SOURCE_DIR}/Interactor/Fields")
  target_link_libraries(PhysCamBenchmarks PRIVATE
    PhysCam::Interactor VTK::FiltersSources VTK::FiltersCore VTK::InteractionStyle
    VTK::RenderingCore VTK::CommonDataModel PhysCamDeviceProtocols benchmark::benchmark)
  vtk_module_autoinit(TARGETS PhysCamBenchmarks MODULES VTK::InteractionStyle)
  # OpenVDB's mesh-to-level-set beside vtkProximityField, when OpenVDB is here
  # (Debian's libopenvdb-dev; not a dependency of the project).
  find_path(PHYSCAM_OPENVDB_INCLUDE openvdb/tools/MeshToVolume.h)
  find_library(PHYSCAM_OPENVDB_LIBRARY openvdb)
  find_library(PHYSCAM_TBB_LIBRARY tbb)
  if (PHYSCAM_OPENVDB_INCLUDE AND PHYSCAM_OPENVDB_LIBRARY AND PHYSCAM_TBB_LIBRARY)
    target_sources(PhysCamBenchmarks PRIVATE Benchmarks/BenchOpenVdb.cxx)
    target_include_directories(PhysCamBenchmarks SYSTEM PRIVATE "${PHYSCAM_OPENVDB_INCLUDE}")
    target_link_libraries(PhysCamBenchmarks PRIVATE
      "${PHYSCAM_OPENVDB_LIBRARY}" "${PHYSCAM_TBB_LIBRARY}" VTK::FiltersCore)
    message(STATUS "Benchmarks: OpenVDB found, its mesh-to-level-set is benchmarked")
  endif ()
  # ITK's signed Maurer distance map beside vtkVolumeProximityField, when ITK
  # is here (Debian's libinsighttoolkit5-dev; not a dependency of the project).
  find_package(ITK QUIET COMPONENTS ITKCommon ITKDistanceMap)
  if (ITK_FOUND)
    target_sources(PhysCamBenchmarks PRIVATE Benchmarks/BenchItk.cxx)
    # Its targets carry their include folders (no UseITK, which would change
    # every target of this folder).
    target_link_libraries(PhysCamBenchmarks PRIVATE ${ITK_LIBRARIES} VTK::IOImage)
    target_compile_definitions(PhysCamBenchmarks PRIVATE PHYSCAM_COLIN27="${PHYSCAM_COLIN27}")
    message(STATUS "Benchmarks: ITK found, its signed Maurer distance map is benchmarked")
  endif ()
  # A frame of each view inside Colin27's ventricle (needs an X display).
  add_executable(PhysCamRenderBenchmarks Benchmarks/BenchViews.cxx)
  target_link_libraries(PhysCamRenderBenchmarks PRIVATE PhysCamWalkthroughKit benchmark::benchmark)
  target_compile_definitions(PhysCamRenderBenchmarks PRIVATE PHYSCAM_COLIN27="${PHYSCAM_COLIN27}")
  vtk_module_autoinit(TARGETS PhysCamRenderBenchmarks
    MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingFreeType)
  # A smoke run of the quick ones, so that the suite notices a broken
  # benchmark; no timing is judged.
  add_test(NAME bench.smoke
    COMMAND PhysCamBenchmarks --benchmark_min_time=0.001
      "--benchmark_filter=ModelStep|StyleTick|AndPipeline|/128$|ProximityField128/10000|ImplicitDistance16Scaled/10000")
endif ()

# ParaView's plugin (ParaView/), which scripts/test builds into
# PHYSCAM_PARAVIEW_DIR against Debian's ParaView 5.11: pvpython loads it and
# flies a view's camera, the same as the library, bit for bit.
set(PHYSCAM_PARAVIEW_DIR "" CACHE PATH
  "Where the ParaView plugin is built (scripts/test sets it; empty: no ParaView tests)")
if (PHYSCAM_PARAVIEW_DIR AND PHYSCAM_WRAP_PYTHON)
  # The flight; the "Physical Camera Field" filter built in and on a pvserver.
  # The plugin as `cmake --install` puts it into a prefix of its own.
  set(paraview_install "${CMAKE_CURRENT_BINARY_DIR}/paraview-install")
  add_test(NAME paraview.install.clean
    COMMAND "${CMAKE_COMMAND}" -E rm -rf "${paraview_install}")
  add_test(NAME paraview.install.files
    COMMAND "${CMAKE_COMMAND}" --install "${PHYSCAM_PARAVIEW_DIR}/build" --prefix "${paraview_install}")
  set_tests_properties(paraview.install.clean PROPERTIES FIXTURES_SETUP paraview.clean)
  set_tests_properties(paraview.install.files PROPERTIES
    FIXTURES_REQUIRED paraview.clean FIXTURES_SETUP paraview.installed)
  # ParaView's own Python modules first: /usr's are Debian's VTK 9.1.
  set(paraview_python "${PHYSCAM_PARAVIEW_DIR}/python3-paraview/usr/lib/python3/dist-packages")
  foreach (test IN ITEMS flight field installed targets animation)
    add_test(NAME paraview.pvpython.${test}
      COMMAND "${PHYSCAM_PARAVIEW_DIR}/prefix/bin/pvpython"
        "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_${test}.py")
    set_tests_properties(paraview.pvpython.${test} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${paraview_python}:${PHYSCAM_PARAVIEW_DIR}/build/lib/python3/dist-packages;PHYSCAM_PARAVIEW_PLUGIN=${PHYSCAM_PARAVIEW_DIR}/build/lib/paraview-5.11/plugins/PhysCamParaView/PhysCamParaView.so;PHYSCAM_LIBRARY_PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}")
  endforeach ()
  # The animation's track also from the walkthrough's tour's camera-path.vtp.
  set_property(TEST paraview.pvpython.animation APPEND PROPERTY ENVIRONMENT
    "PHYSCAM_WALKTHROUGH_PATH=${CMAKE_CURRENT_BINARY_DIR}/walkthrough/tour/camera-path.vtp")
  set_tests_properties(paraview.pvpython.animation PROPERTIES FIXTURES_REQUIRED walkthrough.tour)
  # The GUI with real X input (xdotool): keys, toolbar, settings; on an X
  # server of its own, so that no other test's window takes the focus.
  # hidapi's calls for a USB device that a test plays on both sides (its
  # descriptors as sysfs has them, its reports both ways on a socket),
  # loaded before the real library into the GUI of one test.
  add_library(PhysCamFakeHidapi SHARED Devices/FakeHidapi.c)
  set_target_properties(PhysCamFakeHidapi PROPERTIES C_VISIBILITY_PRESET default)
  # The keys, the toolbar, the panel, the fields, ParaView moving the camera
  # (paraview.gui), and the devices (paraview.gui.devices): two runs, each on
  # an X server of its own.
  foreach (part IN ITEMS gui gui_devices)
    string(REPLACE "_" "." name "paraview.${part}")
    add_test(NAME ${name}
      COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
        "${Python3_EXECUTABLE}" -m pytest -q -s -p no:cacheprovider
        "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_${part}.py")
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PHYSCAM_FAKE_HIDAPI=$<TARGET_FILE:PhysCamFakeHidapi>;PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH};PHYSCAM_PARAVIEW_PLUGIN_DIR=${PHYSCAM_PARAVIEW_DIR}/build/lib/paraview-5.11/plugins/PhysCamParaView;PHYSCAM_PARAVIEW_PYTHON=${paraview_python};PHYSCAM_PARAVIEW_PLUGIN_PYTHON=${PHYSCAM_PARAVIEW_DIR}/build/lib/python3/dist-packages")
  endforeach ()
  # The installed plugin alone: ParaView's modules on the path, not the build's.
  set_tests_properties(paraview.pvpython.installed PROPERTIES FIXTURES_REQUIRED paraview.installed
    ENVIRONMENT "PYTHONPATH=${paraview_python};PHYSCAM_PARAVIEW_PREFIX=${paraview_install}")
endif ()

# The walkthrough's parts (needs a display: importers, sliders).
add_executable(PhysCamWalkthroughTests Walkthrough/TestWalkthrough.cxx)
target_link_libraries(PhysCamWalkthroughTests PRIVATE PhysCamWalkthroughKit VTK::IOExport
  GTest::gtest_main)
target_compile_definitions(PhysCamWalkthroughTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${PHYSCAM_TEST_OUTPUT_DIR}"
  PHYSCAM_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
vtk_module_autoinit(TARGETS PhysCamWalkthroughTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
    VTK::RenderingVolumeOpenGL2 VTK::RenderingContextOpenGL2)
gtest_discover_tests(PhysCamWalkthroughTests TEST_PREFIX "walkthrough." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300)

add_executable(PhysCamCompareImage Walkthrough/CompareImage.cxx)
target_link_libraries(PhysCamCompareImage PRIVATE VTK::TestingRendering VTK::IOImage)
target_compile_definitions(PhysCamCompareImage PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${PHYSCAM_TEST_OUTPUT_DIR}"
  PHYSCAM_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Baselines")

# The walkthrough program, headless: runs that write frames, then their images
# compared with baselines (fixtures, so a compare runs after its run).
set(walk $<TARGET_FILE:physcam-walkthrough>)
set(sessions "${PROJECT_SOURCE_DIR}/Data/sessions")
set(out "${CMAKE_CURRENT_BINARY_DIR}/walkthrough")
file(MAKE_DIRECTORY "${out}")
# physcam_walkthrough_run(name frames expect [LOG_MATCHES regex] walkthrough arguments...)
function (physcam_walkthrough_run name frames expect)
  cmake_parse_arguments(PARSE_ARGV 3 run "" "LOG_MATCHES" "")
  add_test(NAME example.walkthrough.${name}
    COMMAND "${CMAKE_COMMAND}"
      "-DCOMMAND=${walk};--headless;--no-video;--output;${out}/${name};${run_UNPARSED_ARGUMENTS}"
      "-DDIR=${out}/${name}" "-DFRAMES=${frames}" "-DEXPECT=${expect}"
      "-DLOG_MATCHES=${run_LOG_MATCHES}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckWalkthroughOutput.cmake")
  set_tests_properties(example.walkthrough.${name} PROPERTIES
    FIXTURES_SETUP walkthrough.${name} TIMEOUT 600)
endfunction ()
function (physcam_walkthrough_image run frame baseline)
  add_test(NAME image.walkthrough.${baseline}
    COMMAND PhysCamCompareImage "${out}/${run}/${frame}" ${baseline})
  set_tests_properties(image.walkthrough.${baseline} PROPERTIES FIXTURES_REQUIRED walkthrough.${run})
endfunction ()

# The building tour at a small size: its end is the same on every run (the
# fixed step), a few steps west of the foot of the stairs, facing the
# sculpture; frames of the corridor (the body against its wall), the
# atrium, the stairs and the mezzanine, the flashlight carried and the
# sculpture turned (the camera still: the frames of the targets are the
# only ones that differ).
physcam_walkthrough_run(tour 191
  "target flashlight.*target sculpture.*target orbit.*target camera.*191 frames of 95.0 s .*camera at 8.11 1.70 -7.05"
  --size 480x300 --frame-rate 2)
physcam_walkthrough_image(tour frame-0009.png walkthrough-corridor)
physcam_walkthrough_image(tour frame-0033.png walkthrough-atrium)
physcam_walkthrough_image(tour frame-0088.png walkthrough-stairs)
physcam_walkthrough_image(tour frame-0106.png walkthrough-mezzanine)
physcam_walkthrough_image(tour frame-0171.png walkthrough-flashlight)
physcam_walkthrough_image(tour frame-0181.png walkthrough-sculpture)
physcam_walkthrough_image(tour speed-plot.png walkthrough-speed-plot)
# The HUD with the sliders, a few seconds in.
physcam_walkthrough_run(hud 7 "7 frames of 6.0 s"
  --size 800x500 --frame-rate 1 --sliders --coast 4
  --replay "${CMAKE_CURRENT_BINARY_DIR}/short-walk.txt")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/short-walk.txt"
  "physcam-session 1\n0 0 0 -1 0 0.1 0 0\n2 0 0 -1 0 0 0 0\n")
physcam_walkthrough_image(hud frame-0003.png walkthrough-hud-sliders)
# The volume: the phantom, inspected (small and few frames: llvmpipe ray casts slowly).
physcam_walkthrough_run(volume 21 "21 frames of 20.0 s"
  --size 320x200 --frame-rate 1 --coast 0 "${PROJECT_SOURCE_DIR}/Data/phantom.vti")
physcam_walkthrough_image(volume frame-0012.png walkthrough-volume)
# Inside the phantom's left ventricle (dark: below the iso-value 30, where the
# brain is 51), with a body: pushed about for 16 s it slides along the
# ventricle's walls and stays in it (the same end on every run).
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/ventricle.txt" "physcam-session 1\n"
  "0 0 0 -1 0 0 0 0\n4 0 0 0 0 1 0 0\n6 0 0 -1 0 0 0 0\n10 1 0 0 0 0 0 0\n"
  "13 0 0.8 -0.5 0 0 0 0\n16 0 0 0 0 0 0 0\n")
physcam_walkthrough_run(ventricle 77 "77 frames of 19.0 s .*camera at 23.01 1.99 17.43"
  --size 160x100 --frame-rate 4 --replay "${CMAKE_CURRENT_BINARY_DIR}/ventricle.txt"
  --inside 22,1,1 --iso 30 "${PROJECT_SOURCE_DIR}/Data/phantom.vti")
# The recorded sessions in the Colin27 head (ch2.nii.gz, from mricron-data),
# small. Into the head with explore's body: the air's field is 1, the face's
# 5, and the skin stops the body in contact at the face, along which it
# slides up the side of the nose. Along the left
# lateral ventricle from --inside at the iso-value 45: a body that fits
# (half the 3.53 mm to the walls there) slides along its walls, in contact
# and not, 45 mm back to where it narrows (the same end on every run). Each
# log has a line in contact (contact 1, no floor: -1).
physcam_walkthrough_run(colin27-head 27 "27 frames of 13.0 s .*camera at 3.87 73.33 49.38"
  LOG_MATCHES ",1,-1.0000$" --size 160x100 --frame-rate 2 --preset explore
  --replay "${sessions}/colin27-head.txt" "${PHYSCAM_COLIN27}")
physcam_walkthrough_run(colin27-ventricle 35
  "a body of radius 1.76 mm.*35 frames of 17.0 s .*camera at -22.00 -40.70 22.83"
  LOG_MATCHES ",1,-1.0000$" --size 160x100 --frame-rate 2 --inside -5,4,18 --iso 45
  --replay "${sessions}/colin27-ventricle.txt" "${PHYSCAM_COLIN27}")
# A camera path played back through vtkCameraInterpolator.
physcam_walkthrough_run(play-path 191 "191 frames of the camera path .83 keyframes, 95.0 s"
  --size 320x200 --frame-rate 2 --play-path "${out}/tour/camera-path.txt")
set_tests_properties(example.walkthrough.play-path PROPERTIES FIXTURES_REQUIRED walkthrough.tour)
set_property(TEST example.walkthrough.play-path APPEND PROPERTY ENVIRONMENT PHYSCAM_FRAMES_ONLY=1)
# A video when ffmpeg is there: a stand-in ffmpeg records how it was called;
# a stale frame of an earlier run is removed.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/fake-ffmpeg/ffmpeg"
  "#!/bin/sh\nfor last; do :; done\necho \"$@\" > \"$last\"\n")
file(CHMOD "${CMAKE_CURRENT_BINARY_DIR}/fake-ffmpeg/ffmpeg"
  PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
add_test(NAME example.walkthrough.video
  COMMAND "${CMAKE_COMMAND}" -E env "PATH=${CMAKE_CURRENT_BINARY_DIR}/fake-ffmpeg:$ENV{PATH}"
    "${CMAKE_COMMAND}" "-DCOMMAND=${walk};--headless;--output;${out}/video;--size;160x100;--frame-rate;2;--coast;1;--replay;${CMAKE_CURRENT_BINARY_DIR}/short-walk.txt"
    "-DDIR=${out}/video" -DFRAMES=7 "-DEXPECT=walkthrough.mp4" -DSTALE=1
    "-DVIDEO=-framerate 2.0+ -i .*frame-%04d.png .*libx264 .*walkthrough.mp4"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckWalkthroughOutput.cmake")
# The window, in real time: the short walk replayed through the device, the
# HUD and sliders drawn at every tick, closed by itself after 4 s.
add_test(NAME example.walkthrough.window
  COMMAND physcam-walkthrough --size 640x400 --quit-after 4
    --replay "${CMAKE_CURRENT_BINARY_DIR}/short-walk.txt" --screenshot "${out}/window.png")
set_tests_properties(example.walkthrough.window PROPERTIES
  PASS_REGULAR_EXPRESSION "closed after 4.[0-9] s, [1-9][0-9]+ frames rendered \\([1-9][0-9]* fps while moving\\), camera at -?0.[0-9]+ 1.70 -[2-9]\\.")
# A camera path played in the window, in real time, through vtkCameraInterpolator.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/short-path.txt" "physcam-camera-path 1\n"
  "0 0 1.7 -0.8 0 1.7 -5.8 0 1 0 65\n1 0 1.7 -2 0 1.7 -7 0 1 0 65\n2 0 1.7 -3 -1 1.7 -7.9 0 1 0 65\n")
add_test(NAME example.walkthrough.window-play-path
  COMMAND physcam-walkthrough --size 320x200 --play-path "${CMAKE_CURRENT_BINARY_DIR}/short-path.txt")
set_tests_properties(example.walkthrough.window-play-path PROPERTIES
  PASS_REGULAR_EXPRESSION "played 3 keyframes over 2.0 s")
# The main job as the README runs it: no display, no arguments, the whole
# building tour at full size.
add_test(NAME example.walkthrough.main-job
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY "PHYSCAM_WALKTHROUGH=${walk}"
    "${CMAKE_COMMAND}" "-DCOMMAND=${PROJECT_SOURCE_DIR}/scripts/walkthrough;--no-build;--no-video;--output;${out}/main-job"
    "-DDIR=${out}/main-job" -DFRAMES=952 "-DEXPECT=no display.*952 frames of 95.1 s"
    "-DEXPECT_PROGRESS=physcam-walkthrough: rendering frame [0-9]+ of 952"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckWalkthroughOutput.cmake")
set_tests_properties(example.walkthrough.main-job PROPERTIES TIMEOUT 900)

# What it refuses: a clear message, a non-zero exit, and no output folder.
function (physcam_expect_failure name expect)
  add_test(NAME example.walkthrough.refuses.${name}
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${walk};--headless;--output;${out}/refused-${name};${ARGN}"
      "-DEXPECT=${expect}" "-DABSENT=${out}/refused-${name}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
endfunction ()
set(bad "${CMAKE_CURRENT_BINARY_DIR}/bad-inputs")
file(MAKE_DIRECTORY "${bad}")
file(WRITE "${bad}/not-a-scene.vtp" "this is not VTK XML\n")
file(WRITE "${bad}/scene.xyz" "1 2 3\n")
file(WRITE "${bad}/empty.vtk" "# vtk DataFile Version 3.0\nempty\nASCII\nDATASET POLYDATA\nPOINTS 0 float\n")
file(WRITE "${bad}/no-scalars.vti" "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\">\n<ImageData WholeExtent=\"0 3 0 3 0 3\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 3 0 3 0 3\"><PointData></PointData><CellData></CellData></Piece>\n</ImageData>\n</VTKFile>\n")
file(WRITE "${bad}/bad-session.txt" "physcam-session 1\n0 0 0 7 0 0 0 0\n")
file(WRITE "${bad}/unsorted-session.txt" "physcam-session 1\n1 0 0 0 0 0 0 0\n0.5 0 0 0 0 0 0 0\n")
file(WRITE "${bad}/bad-path.txt" "physcam-camera-path 1\n0 0 0 0 0 0 -1 0 1 0\n")
file(WRITE "${bad}/bad-parameters.json" "{ \"mass\": -1 }\n")
file(WRITE "${bad}/a-file" "not a folder\n")
physcam_expect_failure(missing-file "cannot open .*no such file" "${bad}/no-such-file.vtp")
physcam_expect_failure(unreadable-file "not-a-scene.vtp' holds no geometry" "${bad}/not-a-scene.vtp")
physcam_expect_failure(empty-dataset "empty.vtk' holds no geometry" "${bad}/empty.vtk")
physcam_expect_failure(unknown-format "not a format this program reads" "${bad}/scene.xyz")
physcam_expect_failure(volume-without-scalars "no-scalars.vti' is a volume with no scalars"
  "${bad}/no-scalars.vti")
physcam_expect_failure(unknown-preset "unknown preset 'warp'" --preset warp)
physcam_expect_failure(bad-size "--size takes WxH" --size 12)
physcam_expect_failure(bad-frame-rate "--frame-rate takes" --frame-rate 0)
physcam_expect_failure(bad-dead-zone "--dead-zone takes a number from 0 to 0.9" --dead-zone 1.5)
physcam_expect_failure(bad-sensitivity "--sensitivity takes T or T,R" --sensitivity 2,nan)
physcam_expect_failure(bad-inside "--inside takes X,Y,Z" --inside 1,nan,2)
physcam_expect_failure(iso-on-the-building "--iso is for a volume" --iso 3)
# A start in the phantom's brain (51, visible at the iso-value 30) or off the
# volume: no cavity to stay in.
physcam_expect_failure(inside-in-matter "--inside 0,0,0 is in what the volume shows \\([0-9.]+ deep\\), not in a cavity"
  --inside 0,0,0 --iso 30 "${PROJECT_SOURCE_DIR}/Data/phantom.vti")
physcam_expect_failure(inside-off-the-volume "--inside 1000,0,0 is outside the volume"
  --inside 1000,0,0 --iso 30 "${PROJECT_SOURCE_DIR}/Data/phantom.vti")
physcam_expect_failure(iso-outside-the-volume "IsoValue = 1000 is outside the data's range"
  --iso 1000 "${PROJECT_SOURCE_DIR}/Data/phantom.vti")
physcam_expect_failure(unwritable-output "cannot create the folder" --output /proc/no-such-folder/frames)
physcam_expect_failure(output-is-a-file "not a folder" --output "${bad}/a-file")
physcam_expect_failure(bad-session "line 2: axis 2" --replay "${bad}/bad-session.txt")
physcam_expect_failure(unsorted-session "line 3" --replay "${bad}/unsorted-session.txt")
physcam_expect_failure(missing-session "cannot read the replay file" --replay "${bad}/no-such-session.txt")
physcam_expect_failure(bad-camera-path "line 2: a keyframe is 11 numbers" --play-path "${bad}/bad-path.txt")
physcam_expect_failure(bad-parameters "bad-parameters.json' were refused" --parameters "${bad}/bad-parameters.json")
physcam_expect_failure(bad-field "has no point array 'Nope'"
  --field "${PROJECT_SOURCE_DIR}/Data/building-viscosity.vti" --field-array Nope)
physcam_expect_failure(field-not-an-image "holds no image" --field "${bad}/scene.xyz")
file(WRITE "${bad}/flat-field.vti" "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\">\n<ImageData WholeExtent=\"0 1 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 1 0 1 0 0\"><PointData Scalars=\"v\"><DataArray type=\"Float32\" Name=\"v\" format=\"ascii\">1 2 3 4</DataArray></PointData><CellData></CellData></Piece>\n</ImageData>\n</VTKFile>\n")
physcam_expect_failure(field-refused "the viscosity field was refused: .*three-dimensional"
  --field "${bad}/flat-field.vti")
# The second round: special files (each refused at once: a test that hangs
# fails on its timeout), huge sessions, integer overflows, broken meshes.
if (NOT EXISTS "${bad}/fifo")
  execute_process(COMMAND mkfifo "${bad}/fifo")
endif ()
file(WRITE "${bad}/endless-session.txt" "physcam-session 1\n0 0 0 0 0 0 0 0\n1e300 0 0 -1 0 0 0 0\n")
file(WRITE "${bad}/endless-path.txt" "physcam-camera-path 1\n0 0 0 5 0 0 0 0 1 0 30\n1e300 0 0 4 0 0 0 0 1 0 30\n")
file(WRITE "${bad}/bad-index.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
file(WRITE "${bad}/bad-index-with-materials.mtl" "newmtl red\nKd 1 0 0\n")
file(WRITE "${bad}/bad-index-with-materials.obj"
  "mtllib bad-index-with-materials.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
file(WRITE "${bad}/empty.vti" "")
physcam_expect_failure(fifo-file "fifo' is a FIFO \\(named pipe\\), not a regular file" "${bad}/fifo")
physcam_expect_failure(device-file "'/dev/zero' is a character device" /dev/zero)
physcam_expect_failure(folder-file "is a folder, not a regular file" "${bad}")
physcam_expect_failure(fifo-session "cannot read the replay file: .*FIFO" --replay "${bad}/fifo")
physcam_expect_failure(device-session "cannot read the replay file: .*character device"
  --replay /dev/urandom)
physcam_expect_failure(endless-session "line 3: the time 1e\\+300 s is beyond the longest session"
  --replay "${bad}/endless-session.txt")
physcam_expect_failure(fifo-parameters "FIFO" --parameters "${bad}/fifo")
physcam_expect_failure(device-parameters "character device" --parameters /dev/zero)
physcam_expect_failure(fifo-camera-path "FIFO" --play-path "${bad}/fifo")
physcam_expect_failure(device-camera-path "character device" --play-path /dev/zero)
physcam_expect_failure(endless-camera-path "line 3: the time is beyond" --play-path "${bad}/endless-path.txt")
physcam_expect_failure(fifo-field "the field is refused: .*FIFO" --field "${bad}/fifo")
physcam_expect_failure(device-field "the field is refused: .*character device" --field /dev/zero)
physcam_expect_failure(folder-field "the field is refused: .*is a folder" --field "${bad}")
physcam_expect_failure(empty-field "is an empty file, not a VTK image" --field "${bad}/empty.vti")
physcam_expect_failure(wrapping-size "--size takes WxH" --size 4294967360x64)
physcam_expect_failure(huge-size "--size takes WxH" --size 99999999999999999999x64)
physcam_expect_failure(obj-bad-index "bad-index.obj' is refused: polygon 0 names point 6, but the data set has 3 points"
  "${bad}/bad-index.obj")
physcam_expect_failure(obj-with-materials-bad-index
  "bad-index-with-materials.obj' is refused: polygon 0 names point 8, but the data set has 3 points"
  "${bad}/bad-index-with-materials.obj")
# Scenes the camera cannot fly at their own scale: every point at one place,
# wider than the camera's lengths (1e15), or so far from the origin for their
# size that positions there are coarser than a millionth of the scene (a
# triangle 1.41 across at z = 1e20, in doubles: positions 16 384 apart).
file(WRITE "${bad}/one-place.obj" "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n")
file(WRITE "${bad}/astronomical.obj" "v 0 0 0\nv 1e16 0 0\nv 0 1e16 0\nf 1 2 3\n")
function (physcam_write_double_triangles file points connectivity offsets)
  list(LENGTH offsets polys)
  string(REGEX MATCHALL "[^ ]+" coordinates "${points}")
  list(LENGTH coordinates count)
  math(EXPR count "${count} / 3")
  file(WRITE "${file}" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n"
    "<PolyData><Piece NumberOfPoints=\"${count}\" NumberOfPolys=\"${polys}\">\n"
    "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">${points}</DataArray></Points>\n"
    "<Polys><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">${connectivity}</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">${offsets}</DataArray></Polys>\n"
    "</Piece></PolyData></VTKFile>\n")
endfunction ()
physcam_write_double_triangles("${bad}/far-out.vtp" "0 0 1e20 1 0 1e20 0 1 1e20" "0 1 2" "3")
physcam_expect_failure(scene-at-one-place "one-place.obj' has no extent: all its points are at one place"
  "${bad}/one-place.obj")
physcam_expect_failure(scene-too-large
  "astronomical.obj' is 1.41e\\+16 units across, beyond the 1e15 units that the camera's lengths reach"
  "${bad}/astronomical.obj")
physcam_expect_failure(scene-far-out
  "far-out.vtp' lies 1e\\+20 units from the origin and is 1.41 across: there positions are 1.64e\\+04 units apart"
  "${bad}/far-out.vtp")
# A corner at NaN (VTK's bounds pass over it): the scene's field is refused,
# naming it, and so the run.
file(WRITE "${bad}/nan-corner.stl" "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
  "vertex nan 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n"
  "vertex 0 0 0\nvertex 0 1 0\nvertex 1 1 0\nendloop\nendfacet\nendsolid s\n")
physcam_expect_failure(scene-with-a-nan-corner
  "no viscosity field could be made from the surfaces \\(the scene is refused: triangle 0 has a corner, point 1, at nan 0 0, which is not a finite place\\)"
  "${bad}/nan-corner.stl")
# A square 2.83e6 across at z = 1e16 (positions 2 apart there, finer than a
# millionth of it): framed from a distance of its own size, the camera flies.
# A step of 1 from the centre, as the framing once took, is lost there: the
# pose was degenerate and the camera stayed where it was framed (x = 1e6).
physcam_write_double_triangles("${bad}/far-from-the-origin.vtp"
  "0 0 1e16 2e6 0 1e16 0 2e6 1e16 2e6 2e6 1e16" "0 1 2 1 3 2" "3 6")
physcam_walkthrough_run(far-from-the-origin 21
  "21 frames of 20.0 s .*camera at 3[0-9][0-9][0-9][0-9][0-9][0-9]\\.[0-9][0-9] 3[0-9][0-9][0-9][0-9][0-9][0-9]\\.[0-9][0-9] 1000000000[0-9]+\\.[0-9][0-9]"
  --size 160x100 --frame-rate 1 --coast 0 "${bad}/far-from-the-origin.vtp")
foreach (name fifo-file device-file fifo-session device-session fifo-parameters device-parameters
    fifo-camera-path device-camera-path fifo-field device-field)
  set_tests_properties(example.walkthrough.refuses.${name} PROPERTIES TIMEOUT 30)
endforeach ()
# A cloud of points (no surface to slow near): shown and flown without a field.
file(WRITE "${bad}/points.vtp" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n<PolyData><Piece NumberOfPoints=\"4\" NumberOfVerts=\"1\">\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n<Verts><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray></Verts>\n</Piece></PolyData>\n</VTKFile>\n")
add_test(NAME example.walkthrough.point-cloud
  COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${walk};--headless;--no-video;--output;${out}/point-cloud;--size;160x100;--frame-rate;2;--coast;0;--replay;${CMAKE_CURRENT_BINARY_DIR}/short-walk.txt;${bad}/points.vtp"
    "-DDIR=${out}/point-cloud" -DFRAMES=5 "-DEXPECT=no viscosity field: the scene has no surfaces.*5 frames"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckWalkthroughOutput.cmake")
# One triangle (it crashed the proximity field): a walkthrough like any other.
file(WRITE "${bad}/one-triangle.stl"
  "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n")
add_test(NAME example.walkthrough.one-triangle
  COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${walk};--headless;--no-video;--output;${out}/one-triangle;--size;160x100;--frame-rate;2;--coast;0;--replay;${CMAKE_CURRENT_BINARY_DIR}/short-walk.txt;${bad}/one-triangle.stl"
    "-DDIR=${out}/one-triangle" -DFRAMES=5 "-DEXPECT=5 frames"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckWalkthroughOutput.cmake")
# Without any X display (the program itself, not scripts/walkthrough).
add_test(NAME example.walkthrough.refuses.no-display
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY
    "${CMAKE_COMMAND}" "-DCOMMAND=${walk};--headless;--output;${out}/refused-no-display"
    "-DEXPECT=rendering needs an X display.*xvfb-run" "-DABSENT=${out}/refused-no-display"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
if (PHYSCAM_WRAP_PYTHON)
  add_test(NAME example.python.headless
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/physical_camera.py"
      "${CMAKE_CURRENT_BINARY_DIR}/physical_camera.png")
  set_tests_properties(example.python.headless PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}"
    PASS_REGULAR_EXPRESSION "view written to")
  # Without any display: run again under a virtual one when xvfb-run is
  # there, else a clear message and a non-zero exit (never an abort).
  add_test(NAME example.python.no-display
    COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}"
      "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/physical_camera.py"
      "${CMAKE_CURRENT_BINARY_DIR}/physical_camera-no-display.png")
  set_tests_properties(example.python.no-display PROPERTIES PASS_REGULAR_EXPRESSION "view written to")
  add_test(NAME example.python.no-display-no-xvfb
    COMMAND "${CMAKE_COMMAND}"
      "-DCOMMAND=${CMAKE_COMMAND};-E;env;--unset=DISPLAY;PATH=/nonexistent;PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH};${Python3_EXECUTABLE};${PROJECT_SOURCE_DIR}/Examples/Python/physical_camera.py;${CMAKE_CURRENT_BINARY_DIR}/physical_camera-no-xvfb.png"
      "-DEXPECT=rendering needs an X display.*xvfb-run -a"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
  # Real X input (xdotool) into the real window, outcomes read from what the
  # program prints; on an X server of its own, so that no other test's window
  # takes the keyboard focus meanwhile.
  # physcam_x_window_test(part timeout): X/test_window_<part>.py as x.window.<part>.
  function (physcam_x_window_test part timeout)
    add_test(NAME x.window.${part}
      COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
        "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
        "${CMAKE_CURRENT_SOURCE_DIR}/X/test_window_${part}.py")
    set_tests_properties(x.window.${part} PROPERTIES TIMEOUT ${timeout}
      ENVIRONMENT "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH};PHYSCAM_WALKTHROUGH=$<TARGET_FILE:physcam-walkthrough>")
  endfunction ()
  physcam_x_window_test(keys 300)
  # The web view (physcam.web) in Debian's headless Chromium through
  # playwright, its server under an X server of its own; the example
  # notebook in a real kernel; and what the page may send, without a
  # browser. The venv with trame, playwright and the kernel is the test
  # command's (PHYSCAM_WEB_PYTHON).
  set(PHYSCAM_WEB_PYTHON "" CACHE FILEPATH "the Python of the venv with trame and playwright")
  if (PHYSCAM_WEB_PYTHON)
    set(physcam_web_env
      "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}"
      "PHYSCAM_WEB_PYTHON=${PHYSCAM_WEB_PYTHON}"
      "PHYSCAM_HID_REPLAY=$<TARGET_FILE:physcam-hid-replay>"
      "PHYSCAM_BUILD_DIR=${CMAKE_BINARY_DIR}")
    foreach (part page notebook messages)
      set(file web)
      if (NOT part STREQUAL "page")
        set(file ${part})
      endif ()
      add_test(NAME web.${part}
        COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
          "${PHYSCAM_WEB_PYTHON}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/Web/test_${file}.py")
      set_tests_properties(web.${part} PROPERTIES TIMEOUT 600 ENVIRONMENT "${physcam_web_env}")
    endforeach ()
  endif ()
  # The X server's key state that the ParaView plugin asks (plain C++ over
  # xcb), with keys held through xdotool on an X server of its own.
  find_package(X11)
  if (TARGET X11::xcb)
    add_executable(PhysCamXKeyStateTests X/TestXKeyState.cxx
      "${PROJECT_SOURCE_DIR}/ParaView/Plugin/PhysCamXKeyState.cxx")
    target_include_directories(PhysCamXKeyStateTests PRIVATE "${PROJECT_SOURCE_DIR}/ParaView/Plugin")
    target_compile_definitions(PhysCamXKeyStateTests PRIVATE PHYSCAM_HAVE_XCB)
    target_link_libraries(PhysCamXKeyStateTests PRIVATE X11::xcb GTest::gtest_main)
    add_test(NAME x.keystate
      COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:PhysCamXKeyStateTests>)
    set_tests_properties(x.keystate PROPERTIES TIMEOUT 120)
  endif ()
  # Every key, the mouse, coasting, the walkthrough's own keys, the presets,
  # and the CPU at rest with and without a device; and vedo.
  physcam_x_window_test(use 600)
  # The targets: T walks them, W carries the flashlight, the orbit keeps its pivot.
  physcam_x_window_test(targets 300)
  add_test(NAME x.vedo
    COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
      "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/X/test_vedo.py")
  set_tests_properties(x.vedo PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}")
  # The Python walkthrough replays the tour to the same end as the C++ one.
  add_test(NAME example.python.walkthrough
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Walkthrough/walkthrough.py"
      --headless "${out}/python" --frame-rate 2 --size 480x300 --sliders)
  set_tests_properties(example.python.walkthrough PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PHYSCAM_BUILD_PYTHONPATH}"
    PASS_REGULAR_EXPRESSION "191 frames in .*camera at 8.11 1.70 -7.05")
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

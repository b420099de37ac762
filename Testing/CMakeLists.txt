find_package(GTest REQUIRED)
include(GoogleTest)

# The physics core: plain C++, no VTK include, no window.
add_executable(PhysCamCoreTests
  Core/TestPhysicsChecks.cxx
  Core/TestModel.cxx)
target_link_libraries(PhysCamCoreTests PRIVATE PhysCam::Interactor GTest::gtest_main)
target_compile_options(PhysCamCoreTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
gtest_discover_tests(PhysCamCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# The VTK adapters. Rendering is only needed by the image tests.
find_package(VTK REQUIRED COMPONENTS
  CommonCore FiltersSources InteractionStyle RenderingCore RenderingOpenGL2
  RenderingFreeType TestingRendering IOImage)
set(PHYSCAM_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${PHYSCAM_TEST_OUTPUT_DIR}")

add_executable(PhysCamVtkTests
  Vtk/TestParameters.cxx
  Vtk/TestStyle.cxx)
target_link_libraries(PhysCamVtkTests PRIVATE
  PhysCam::Interactor VTK::FiltersSources VTK::RenderingCore GTest::gtest_main)
target_compile_definitions(PhysCamVtkTests PRIVATE
  PHYSCAM_TEST_OUTPUT_DIR="${PHYSCAM_TEST_OUTPUT_DIR}")
gtest_discover_tests(PhysCamVtkTests TEST_PREFIX "vtk." DISCOVERY_TIMEOUT 60)

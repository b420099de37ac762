find_package(GTest REQUIRED)
include(GoogleTest)

# The physics core: plain C++, no VTK include, no window.
add_executable(PhysCamCoreTests
  Core/TestPhysicsChecks.cxx
  Core/TestModel.cxx)
target_link_libraries(PhysCamCoreTests PRIVATE PhysCam::Interactor GTest::gtest_main)
target_compile_options(PhysCamCoreTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
gtest_discover_tests(PhysCamCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# The parameter-file fuzzer: built by scripts/fuzz with clang, in a build of
# its own (PHYSCAM_BUILD_FUZZERS=ON), the library instrumented for coverage.
add_executable(FuzzParameters FuzzParameters.cxx)
target_link_libraries(FuzzParameters PRIVATE PhysCam::Interactor VTK::CommonCore)
target_link_options(FuzzParameters PRIVATE -fsanitize=fuzzer)

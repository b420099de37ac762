# A separate application that uses an installed PhysCam, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(PhysCamConsumer C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(PhysCam REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE
  PhysCam::Interactor PhysCam::Devices VTK::FiltersSources VTK::RenderingCore)

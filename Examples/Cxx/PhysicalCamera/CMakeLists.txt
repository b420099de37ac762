# The physical camera in a VTK application: copy this folder and build it
# against an installed PhysCam:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/physcam && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(PhysicalCamera C CXX)

find_package(VTK REQUIRED COMPONENTS
  CommonCore FiltersSources InteractionStyle RenderingCore RenderingFreeType RenderingOpenGL2)
find_package(PhysCam REQUIRED)

add_executable(PhysicalCamera PhysicalCamera.cxx)
target_link_libraries(PhysicalCamera PRIVATE ${VTK_LIBRARIES} PhysCam::Interactor PhysCam::Devices)
vtk_module_autoinit(TARGETS PhysicalCamera MODULES ${VTK_LIBRARIES})

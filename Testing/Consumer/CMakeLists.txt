# A separate application that uses an installed PhysCam, as a user's would.
# PHYSCAM_FIND_VTK_FIRST: find_package(VTK COMPONENTS ...) before
# find_package(PhysCam), as most applications do; the application's
# VTK_LIBRARIES must survive PhysCam's own look for VTK (and link).
cmake_minimum_required(VERSION 3.16)
project(PhysCamConsumer C CXX)
set(CMAKE_CXX_STANDARD 17)
option(PHYSCAM_FIND_VTK_FIRST "find VTK before PhysCam" OFF)
if (PHYSCAM_FIND_VTK_FIRST)
  find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore)
  set(application_vtk_libraries "${VTK_LIBRARIES}")
  find_package(PhysCam REQUIRED)
  if (NOT VTK_LIBRARIES STREQUAL application_vtk_libraries)
    message(FATAL_ERROR "find_package(PhysCam) changed VTK_LIBRARIES from "
      "'${application_vtk_libraries}' to '${VTK_LIBRARIES}'")
  endif ()
else ()
  find_package(PhysCam REQUIRED)
  find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore)
endif ()
add_executable(consumer consumer.cxx)
# ${VTK_LIBRARIES}, as VTK's own examples link: the variable is what is tested.
target_link_libraries(consumer PRIVATE PhysCam::Interactor PhysCam::Devices ${VTK_LIBRARIES})

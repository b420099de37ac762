# PhysCam::Devices. hidapi (Debian ships no CMake config: pkg-config), the
# hidraw backend by default so that spacenavd keeps working; libspnav when
# found.
find_package(PkgConfig REQUIRED)
set(PHYSCAM_HIDAPI_BACKEND "hidraw" CACHE STRING "hidapi backend: hidraw or libusb")
set_property(CACHE PHYSCAM_HIDAPI_BACKEND PROPERTY STRINGS hidraw libusb)
pkg_check_modules(PHYSCAM_HIDAPI REQUIRED IMPORTED_TARGET "hidapi-${PHYSCAM_HIDAPI_BACKEND}")
find_path(PHYSCAM_SPNAV_INCLUDE_DIR spnav.h)
find_library(PHYSCAM_SPNAV_LIBRARY spnav)

vtk_module_add_module(PhysCam::Devices
  CLASSES vtkSpaceballDevice
  SOURCES PhysCamDeviceReader.cxx PhysCamHidBackend.cxx PhysCamSerialBackend.cxx PhysCamSpnavBackend.cxx
    PhysCamXWake.cxx
  PRIVATE_HEADERS PhysCamDeviceBackend.h PhysCamDeviceReader.h PhysCamXWake.h)
vtk_module_include(PhysCam::Devices INTERFACE "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
vtk_module_link(PhysCam::Devices PRIVATE PhysCamDeviceProtocols PkgConfig::PHYSCAM_HIDAPI)
vtk_module_definitions(PhysCam::Devices PRIVATE
  "PHYSCAM_HIDAPI_BACKEND=\"${PHYSCAM_HIDAPI_BACKEND}\"")
if (PHYSCAM_SPNAV_INCLUDE_DIR AND PHYSCAM_SPNAV_LIBRARY)
  vtk_module_include(PhysCam::Devices PRIVATE "${PHYSCAM_SPNAV_INCLUDE_DIR}")
  vtk_module_link(PhysCam::Devices PRIVATE "${PHYSCAM_SPNAV_LIBRARY}")
  vtk_module_definitions(PhysCam::Devices PRIVATE PHYSCAM_HAVE_SPNAV)
endif ()
vtk_module_include(PhysCam::Devices PRIVATE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Protocols>")
# A device at rest wakes VTK's X event loop from its reader thread
# (PhysCamXWake.h) instead of polling with a short timer.
find_package(X11)
if (X11_FOUND AND X11_xcb_FOUND)
  vtk_module_link(PhysCam::Devices PRIVATE X11::X11 X11::xcb)
  vtk_module_definitions(PhysCam::Devices PRIVATE PHYSCAM_HAVE_XCB)
endif ()
find_package(Threads REQUIRED)
vtk_module_link(PhysCam::Devices PRIVATE Threads::Threads)

# The command-line tool: list devices, show live input, record a session.
add_executable(physcam-devices Tools/physcam-devices.cxx)
target_include_directories(physcam-devices PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(physcam-devices PRIVATE PhysCam::Devices PhysCamDeviceProtocols)
install(TARGETS physcam-devices RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES udev/69-physcam.rules DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/physcam")

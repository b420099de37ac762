# PhysCam::Devices (its files and what it links: PhysCamDevicesSources.cmake).
include("${CMAKE_CURRENT_SOURCE_DIR}/PhysCamDevicesSources.cmake")
vtk_module_add_module(PhysCam::Devices
  CLASSES ${physcam_devices_classes}
  SOURCES ${physcam_devices_sources}
  PRIVATE_HEADERS ${physcam_devices_private_headers})
vtk_module_include(PhysCam::Devices INTERFACE "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
physcam_devices_link(PhysCam::Devices "${CMAKE_CURRENT_SOURCE_DIR}")

# The command-line tool: list devices, show live input, record a session.
add_executable(physcam-devices Tools/physcam-devices.cxx)
target_include_directories(physcam-devices PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(physcam-devices PRIVATE PhysCam::Devices PhysCamDeviceProtocols)
install(TARGETS physcam-devices RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES udev/69-physcam.rules DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/physcam")

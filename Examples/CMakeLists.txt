# The walkthrough program: opens a scene with the physical camera.
add_executable(physcam-walkthrough PhysCamWalkthrough.cxx)
target_include_directories(physcam-walkthrough PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(physcam-walkthrough PRIVATE
  PhysCam::Interactor PhysCam::Devices
  VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources VTK::IOGeometry VTK::IOImage
  VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::InteractionStyle VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS physcam-walkthrough
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS physcam-walkthrough RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

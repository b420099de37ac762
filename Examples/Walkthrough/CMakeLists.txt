# The walkthrough, an application: the building, volumes and your own data
# with the physical camera; its kit (scenes, HUD, recording, progress), the
# generator of its built-in data, and its Python twin.

# What the walkthrough is made of, shared with its tests.
add_library(PhysCamWalkthroughKit STATIC
  PhysCamBuilding.cxx
  PhysCamHud.cxx
  PhysCamProgress.cxx
  PhysCamRecording.cxx
  PhysCamScene.cxx
  PhysCamTargetCycle.cxx
  PhysCamVolumeViews.cxx)
target_include_directories(PhysCamWalkthroughKit PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(PhysCamWalkthroughKit PRIVATE
  "PHYSCAM_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_link_libraries(PhysCamWalkthroughKit PUBLIC
  PhysCam::Interactor
  VTK::ChartsCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources
  VTK::IOGeometry VTK::IOImage VTK::IOImport VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::InteractionStyle VTK::InteractionWidgets VTK::RenderingAnnotation VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::ViewsContext2D)

set(physcam_walkthrough_autoinit VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle VTK::RenderingVolumeOpenGL2 VTK::RenderingContextOpenGL2)

# The kit's own files create charts and volume mappers: the factories they
# need are initialized there.
vtk_module_autoinit(TARGETS PhysCamWalkthroughKit MODULES ${physcam_walkthrough_autoinit})

add_executable(physcam-walkthrough PhysCamWalkthrough.cxx)
target_link_libraries(physcam-walkthrough PRIVATE PhysCamWalkthroughKit PhysCam::Devices)
vtk_module_autoinit(TARGETS physcam-walkthrough MODULES ${physcam_walkthrough_autoinit})

add_executable(physcam-make-data PhysCamMakeData.cxx)
target_link_libraries(physcam-make-data PRIVATE PhysCamWalkthroughKit)
vtk_module_autoinit(TARGETS physcam-make-data MODULES ${physcam_walkthrough_autoinit})

install(TARGETS physcam-walkthrough physcam-make-data RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Data/" DESTINATION "${CMAKE_INSTALL_DATADIR}/physcam/Data")
install(FILES walkthrough.py DESTINATION "${CMAKE_INSTALL_DATADIR}/physcam/Examples/Walkthrough")

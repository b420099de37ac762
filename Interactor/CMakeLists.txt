include("${CMAKE_CURRENT_SOURCE_DIR}/PhysCamInteractorSources.cmake")
vtk_module_add_module(PhysCam::Interactor
  CLASSES ${physcam_interactor_classes}
  SOURCES ${physcam_interactor_sources}
  PRIVATE_HEADERS ${physcam_interactor_private_headers}
  NOWRAP_HEADERS ${physcam_interactor_core_headers})
vtk_module_include(PhysCam::Interactor INTERFACE "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# The layers' folders, for the module's own files and for the build tree's users.
foreach (folder IN LISTS physcam_interactor_folders)
  vtk_module_include(PhysCam::Interactor PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${folder}>")
endforeach ()
vtk_module_compile_options(PhysCam::Interactor PRIVATE ${physcam_interactor_compile_options})

# The X server's times of key events (PhysCamXKeyTimes.h), where VTK renders
# through X.
find_package(X11)
if (X11_FOUND)
  vtk_module_link(PhysCam::Interactor PRIVATE X11::X11)
  vtk_module_definitions(PhysCam::Interactor PRIVATE PHYSCAM_HAVE_X11)
endif ()

set(classes
  vtkInteractorStylePhysicalCamera
  vtkPhysicalCameraInputSource
  vtkPhysicalCameraParameters
  vtkProximityField
  vtkVolumeProximityField)

# The physics core: plain C++ with no VTK include, installed for C++ users
# who want the model alone, and not wrapped.
set(core_headers
  PhysCamCollision.h
  PhysCamDistanceField.h
  PhysCamField.h
  PhysCamFiles.h
  PhysCamKeyTimeline.h
  PhysCamMemory.h
  PhysCamMath.h
  PhysCamModel.h
  PhysCamAxisStep.h
  PhysCamParameters.h
  PhysCamParameterFile.h
  PhysCamParameterTable.h
  PhysCamPresets.h)

vtk_module_add_module(PhysCam::Interactor
  CLASSES ${classes}
  SOURCES PhysCamModel.cxx PhysCamParameters.cxx PhysCamParameterFile.cxx PhysCamPresets.cxx PhysCamAxisStep.cxx PhysCamRotation.cxx
    PhysCamField.cxx PhysCamFiles.cxx PhysCamKeyTimeline.cxx PhysCamXKeyTimes.cxx PhysCamMemory.cxx PhysCamDistanceField.cxx PhysCamCollision.cxx vtkPhysCamImageField.cxx vtkPhysCamCollisionScene.cxx
  PRIVATE_HEADERS vtkPhysCamImageField.h vtkPhysCamCollisionScene.h PhysCamXKeyTimes.h
  NOWRAP_HEADERS ${core_headers})
vtk_module_include(PhysCam::Interactor INTERFACE "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# Determinism: no fused multiply-add contraction, so that every build of the
# model computes the same bits for the same inputs.
vtk_module_compile_options(PhysCam::Interactor PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# The core's files call one another at every step (the model, its rotation,
# its axis steps): calls inside the library go straight to their functions,
# not through the dynamic linker's tables (nothing interposes them).
vtk_module_compile_options(PhysCam::Interactor PRIVATE
  $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

# The X server's times of key events (PhysCamXKeyTimes.h), where VTK renders
# through X.
find_package(X11)
if (X11_FOUND)
  vtk_module_link(PhysCam::Interactor PRIVATE X11::X11)
  vtk_module_definitions(PhysCam::Interactor PRIVATE PHYSCAM_HAVE_X11)
endif ()

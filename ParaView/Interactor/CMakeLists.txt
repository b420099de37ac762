# SPDX-License-Identifier: BSD-3-Clause
# The sources of Interactor/, unchanged, with the same compile options as the
# VTK 9.1 build (Interactor/CMakeLists.txt), so that both compute the same
# bits for the same inputs.
set(source "${PHYSCAM_SOURCE_DIR}/Interactor")
set(classes
  vtkInteractorStylePhysicalCamera
  vtkPhysicalCameraInputSource
  vtkPhysicalCameraParameters
  vtkProximityField
  vtkVolumeProximityField)
set(sources)
set(headers)
foreach (class IN LISTS classes)
  list(APPEND sources "${source}/${class}.cxx")
  list(APPEND headers "${source}/${class}.h")
endforeach ()
foreach (name IN ITEMS PhysCamModel PhysCamParameters PhysCamParameterFile PhysCamPresets
    PhysCamAxisStep PhysCamRotation PhysCamField PhysCamFiles PhysCamKeyTimeline PhysCamXKeyTimes
    PhysCamMemory PhysCamDistanceField PhysCamCollision vtkPhysCamImageField vtkPhysCamCollisionScene)
  list(APPEND sources "${source}/${name}.cxx")
endforeach ()
vtk_module_add_module(PhysCamParaView::Interactor
  SOURCES ${sources}
  HEADERS ${headers})
vtk_module_include(PhysCamParaView::Interactor PUBLIC "$<BUILD_INTERFACE:${source}>")
vtk_module_compile_options(PhysCamParaView::Interactor PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
vtk_module_compile_options(PhysCamParaView::Interactor PRIVATE
  $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

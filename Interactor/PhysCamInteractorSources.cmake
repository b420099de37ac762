# SPDX-License-Identifier: BSD-3-Clause
# The files of the Interactor module, once: for its build against Debian's
# VTK (Interactor/CMakeLists.txt) and against ParaView's (ParaView/Interactor).
# Three folders, one for each layer:
#   Core/   the physics core: plain C++ with no VTK include (the model, its
#           parameters and presets, the keys on the clock, the targets, the
#           contact, camera paths, safe files);
#   Fields/ the distance and parameter fields: the plain distance transform
#           and the VTK filters over it;
#   Vtk/    the VTK classes, thin adapters over the core: the controller, the
#           window's style, the parameters, the input sources, the camera
#           path, and what a volume shows from inside (its walls, the slices
#           that follow the camera).
set(physcam_interactor_folders Core Fields Vtk)

set(physcam_interactor_classes
  Vtk/vtkInteractorStylePhysicalCamera
  Vtk/vtkPhysicalCameraController
  Vtk/vtkPhysicalCameraInputSource
  Vtk/vtkPhysicalCameraParameters
  Vtk/vtkPhysCamCameraPath
  Vtk/vtkPhysCamEndoscopicView
  Vtk/vtkPhysCamSliceViews
  Fields/vtkPhysCamBoundarySurface
  Fields/vtkProximityField
  Fields/vtkVolumeProximityField)

# The physics core (and the fields' plain transform): no VTK include,
# installed for C++ users who want the model alone, and not wrapped.
set(physcam_interactor_core_headers
  Core/PhysCamCameraPath.h
  Core/PhysCamCollision.h
  Fields/PhysCamDistanceField.h
  Core/PhysCamField.h
  Core/PhysCamFiles.h
  Core/PhysCamKeyBindings.h
  Core/PhysCamKeyTimeline.h
  Core/PhysCamMemory.h
  Core/PhysCamMath.h
  Core/PhysCamModel.h
  Core/PhysCamAxisStep.h
  Core/PhysCamParameters.h
  Core/PhysCamParameterFile.h
  Core/PhysCamParameterTable.h
  Core/PhysCamPresets.h
  Core/PhysCamSchedule.h
  Core/PhysCamServerClock.h
  Core/PhysCamTargets.h)

set(physcam_interactor_sources
  Core/PhysCamModel.cxx Core/PhysCamParameters.cxx Core/PhysCamParameterFile.cxx
  Core/PhysCamPresets.cxx Core/PhysCamAxisStep.cxx Core/PhysCamRotation.cxx Core/PhysCamField.cxx
  Core/PhysCamFiles.cxx Core/PhysCamKeyTimeline.cxx Core/PhysCamMemory.cxx Core/PhysCamCollision.cxx
  Core/PhysCamKeyBindings.cxx Core/PhysCamTargets.cxx Core/PhysCamSchedule.cxx Core/PhysCamCameraPath.cxx
  Fields/PhysCamDistanceField.cxx Fields/PhysCamTriangleTree.cxx Fields/PhysCamFarField.cxx
  Fields/PhysCamCellBins.cxx Fields/PhysCamClusterBand.cxx Fields/PhysCamMeshFeatures.cxx Fields/PhysCamRegionBand.cxx
  Fields/vtkPhysCamImageField.cxx
  Vtk/PhysCamXKeyTimes.cxx Vtk/vtkPhysCamCollisionScene.cxx
  Vtk/vtkPhysicalCameraControllerTargets.cxx Vtk/vtkPhysicalCameraControllerSources.cxx)

set(physcam_interactor_private_headers
  Fields/PhysCamFarField.h Fields/PhysCamParallel.h Fields/PhysCamTriangleDistance.h
  Fields/PhysCamCellBins.h Fields/PhysCamRadixSort.h Fields/PhysCamRegionBand.h Fields/PhysCamClusterBand.h Fields/PhysCamMeshFeatures.h Fields/PhysCamBandBlocks.h
  Fields/PhysCamTriangleTree.h Fields/vtkPhysCamImageField.h Vtk/vtkPhysCamCollisionScene.h Vtk/PhysCamXKeyTimes.h Vtk/PhysCamErrorText.h
  Vtk/PhysCamSliders.h Vtk/vtkPhysicalCameraControllerInternals.h)

# Determinism: no fused multiply-add contraction, so that every build of the
# model computes the same bits for the same inputs. And the core's files call
# one another at every step (the model, its rotation, its axis steps): calls
# inside the library go straight to their functions, not through the dynamic
# linker's tables (nothing interposes them).
set(physcam_interactor_compile_options
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>
  $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

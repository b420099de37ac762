# SPDX-License-Identifier: BSD-3-Clause
# The files of the Interactor module, once: for its build against Debian's
# VTK (Interactor/CMakeLists.txt) and against ParaView's (ParaView/Interactor).
set(physcam_interactor_classes
  vtkInteractorStylePhysicalCamera
  vtkPhysicalCameraController
  vtkPhysicalCameraInputSource
  vtkPhysicalCameraParameters
  vtkProximityField
  vtkVolumeProximityField)

# The physics core: plain C++ with no VTK include, installed for C++ users
# who want the model alone, and not wrapped.
set(physcam_interactor_core_headers
  PhysCamCollision.h
  PhysCamDistanceField.h
  PhysCamField.h
  PhysCamFiles.h
  PhysCamKeyBindings.h
  PhysCamKeyTimeline.h
  PhysCamMemory.h
  PhysCamMath.h
  PhysCamModel.h
  PhysCamAxisStep.h
  PhysCamParameters.h
  PhysCamParameterFile.h
  PhysCamParameterTable.h
  PhysCamPresets.h
  PhysCamServerClock.h
  PhysCamTargets.h)

set(physcam_interactor_sources
  PhysCamModel.cxx PhysCamParameters.cxx PhysCamParameterFile.cxx PhysCamPresets.cxx
  PhysCamAxisStep.cxx PhysCamRotation.cxx PhysCamField.cxx PhysCamFiles.cxx
  PhysCamKeyTimeline.cxx PhysCamXKeyTimes.cxx PhysCamMemory.cxx PhysCamDistanceField.cxx
  PhysCamCollision.cxx PhysCamKeyBindings.cxx PhysCamTargets.cxx
  vtkPhysCamImageField.cxx vtkPhysCamCollisionScene.cxx
  vtkPhysicalCameraControllerTargets.cxx vtkPhysicalCameraControllerSources.cxx)

set(physcam_interactor_private_headers
  vtkPhysCamImageField.h vtkPhysCamCollisionScene.h PhysCamXKeyTimes.h PhysCamSliders.h
  vtkPhysicalCameraControllerInternals.h)

# Determinism: no fused multiply-add contraction, so that every build of the
# model computes the same bits for the same inputs. And the core's files call
# one another at every step (the model, its rotation, its axis steps): calls
# inside the library go straight to their functions, not through the dynamic
# linker's tables (nothing interposes them).
set(physcam_interactor_compile_options
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>
  $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

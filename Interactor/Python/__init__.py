"""PhysCam: a physically-based camera for VTK.

    from physcam import vtkInteractorStylePhysicalCamera, vtkSpaceballDevice
    style = vtkInteractorStylePhysicalCamera()
    interactor.SetInteractorStyle(style)
    device = vtkSpaceballDevice()
    style.AddInputSource(device)
    device.Open()
"""
# The VTK modules the wrapped classes derive from and return.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401

import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .vtkPhysCamInteractor import (  # noqa: F401
    vtkInteractorStylePhysicalCamera,
    vtkPhysicalCameraParameters,
    vtkProximityField,
    vtkVolumeProximityField,
)

from .vtkPhysCamDevices import vtkSpaceballDevice  # noqa: F401

__all__ = [
    "vtkInteractorStylePhysicalCamera",
    "vtkPhysicalCameraParameters",
    "vtkProximityField",
    "vtkSpaceballDevice",
    "vtkVolumeProximityField",
]

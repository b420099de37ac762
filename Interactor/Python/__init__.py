"""PhysCam: a physically-based camera for VTK.

    from physcam import vtkInteractorStylePhysicalCamera, vtkSpaceballDevice
    style = vtkInteractorStylePhysicalCamera()
    interactor.SetInteractorStyle(style)
    device = vtkSpaceballDevice()
    style.AddInputSource(device)
    device.Open()

Without a window (a notebook, a server, an off-screen plotter), the
controller moves the camera, a light, a prop or an orbit about a pivot:

    from physcam import vtkPhysicalCameraController
    controller = vtkPhysicalCameraController()
    controller.SetDefaultRenderer(renderer)
    controller.SetTargetToLight(light)
    controller.SetDrivingForce(0.0, 0.0, -1.0)
    controller.Advance(1.0 / 60.0)
"""
# The VTK modules the wrapped classes derive from and return.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401

import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .vtkPhysCamInteractor import (  # noqa: F401
    vtkInteractorStylePhysicalCamera,
    vtkPhysicalCameraController,
    vtkPhysicalCameraParameters,
    vtkProximityField,
    vtkVolumeProximityField,
)

from .vtkPhysCamDevices import vtkSpaceballDevice  # noqa: F401

__all__ = [
    "vtkInteractorStylePhysicalCamera",
    "vtkPhysicalCameraController",
    "vtkPhysicalCameraParameters",
    "vtkProximityField",
    "vtkSpaceballDevice",
    "vtkVolumeProximityField",
]

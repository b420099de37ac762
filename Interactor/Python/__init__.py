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

Inside a volume, its walls lit by a headlight and three slices that follow
the camera; a flight kept as a camera path:

    from physcam import (vtkPhysCamCameraPath, vtkPhysCamEndoscopicView,
                         vtkPhysCamSliceViews, vtkVolumeProximityField)
    view = vtkPhysCamEndoscopicView()
    view.SetRenderer(renderer)
    view.SetField(field.GetOutput())        # a vtkVolumeProximityField's
    view.SetMode(vtkPhysCamEndoscopicView.SURFACE)
    slices = vtkPhysCamSliceViews()
    slices.SetImage(image)
    slices.SetField(field.GetOutput())
    slices.SetRenderWindow(window)          # the 3D renderer's viewport:
    slices.SetCamera(renderer.GetActiveCamera())  # (0, 0, 0.7, 1)
    path = vtkPhysCamCameraPath()
    path.Record(t, renderer.GetActiveCamera())    # after each step
    path.WriteFile("camera-path.vtp")

In a browser or a notebook, through trame (a venv with trame):
physcam.web.PhysicalCameraView, and the app ``python3 -m physcam.web``.
"""
# The VTK modules the wrapped classes derive from and return.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401

import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .vtkPhysCamInteractor import (  # noqa: F401
    vtkInteractorStylePhysicalCamera,
    vtkPhysicalCameraController,
    vtkPhysicalCameraParameters,
    vtkPhysCamBoundarySurface,
    vtkPhysCamCameraPath,
    vtkPhysCamEndoscopicView,
    vtkPhysCamSliceViews,
    vtkProximityField,
    vtkVolumeProximityField,
)

from .vtkPhysCamDevices import vtkSpaceballDevice  # noqa: F401

__all__ = [
    "vtkInteractorStylePhysicalCamera",
    "vtkPhysicalCameraController",
    "vtkPhysicalCameraParameters",
    "vtkPhysCamBoundarySurface",
    "vtkPhysCamCameraPath",
    "vtkPhysCamEndoscopicView",
    "vtkPhysCamSliceViews",
    "vtkProximityField",
    "vtkSpaceballDevice",
    "vtkVolumeProximityField",
]

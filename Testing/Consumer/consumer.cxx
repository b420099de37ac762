// SPDX-License-Identifier: BSD-3-Clause
// Drives a camera with the installed PhysCam: the walk preset pushes it one
// way for a second; the program checks it moved as the model says.
// Both spellings of the includes work against the install: bare, as VTK's
// own classes are included, and under physcam/.
#include <PhysCamModel.h>
#include <vtkInteractorStylePhysicalCamera.h>
#include <vtkPhysicalCameraParameters.h>
#include <physcam/PhysCamModel.h>
#include <physcam/vtkInteractorStylePhysicalCamera.h>
#include <physcam/vtkPhysicalCameraParameters.h>
#include <physcam/vtkSpaceballDevice.h>
#include <vtkSpaceballDevice.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkCubeSource> box;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(box->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 5.0);

  vtkNew<vtkInteractorStylePhysicalCamera> style;
  style->SetDefaultRenderer(renderer);
  if (!style->GetParameters()->ApplyPreset("walk") || !style->Advance(0.0))
  {
    return 1;
  }
  const double force = style->GetParameters()->GetMaximumForce();
  style->SetDrivingForce(0.0, 0.0, -force);
  style->Advance(1.0);
  double x[3];
  renderer->GetActiveCamera()->GetPosition(x);
  // Walk: m = 1 kg, k = 6 N·s/m; distance (F/k)(t - τ(1 - e^{-t/τ})), τ = 1/6 s.
  const double tau = 1.0 / 6.0;
  const double expected = 5.0 - force / 6.0 * (1.0 - tau * (1.0 - std::exp(-1.0 / tau)));
  std::printf("camera z = %.12f (expected %.12f)\n", x[2], expected);
  if (std::fabs(x[2] - expected) >= 1e-9)
  {
    return 2;
  }
  // The installed device library: a session that does not exist is refused cleanly.
  vtkNew<vtkSpaceballDevice> device;
  device->SetReplayFile("/nonexistent/session.txt");
  device->GlobalWarningDisplayOff();
  return device->Open() ? 3 : 0;
}

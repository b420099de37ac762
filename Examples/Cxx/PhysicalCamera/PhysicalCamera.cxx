// SPDX-License-Identifier: BSD-3-Clause
// A VTK application flown with the physical camera: a few objects, the
// style, a 6-DOF device when one is plugged in (now or later), and a
// viscosity field that slows the camera near the objects.
//   PhysicalCamera            a window: W/A/S/D, arrows, H for help, Esc quits
//   PhysicalCamera --seconds T  the same, closed after T seconds (for tests)
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkInteractorStylePhysicalCamera.h>
#include <vtkNew.h>
#include <vtkPhysicalCameraParameters.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProximityField.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSpaceballDevice.h>
#include <vtkSphereSource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
void AddObject(vtkRenderer* renderer, vtkAlgorithm* source, double x, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(x, 0.0, 0.0);
  actor->GetProperty()->SetColor(r, g, b);
  renderer->AddActor(actor);
}
} // namespace

int main(int argc, char* argv[])
{
  const double seconds = argc > 2 && std::strcmp(argv[1], "--seconds") == 0 ? std::atof(argv[2]) : 0;

  // An ordinary scene.
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkConeSource> cone;
  AddObject(renderer, sphere, -2.0, 0.9, 0.5, 0.2);
  AddObject(renderer, cube, 0.0, 0.3, 0.6, 0.9);
  AddObject(renderer, cone, 2.0, 0.4, 0.8, 0.4);
  renderer->GetActiveCamera()->SetPosition(0.0, 0.5, 8.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(800, 500);
  window->SetWindowName("PhysCam: the physical camera");
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  // The physical camera.
  vtkNew<vtkInteractorStylePhysicalCamera> style;
  style->SetDefaultRenderer(renderer);
  style->GetParameters()->ApplyPreset("explore");
  interactor->SetInteractorStyle(style);

  // Slower near the objects: viscous friction up to 8 times higher there.
  vtkNew<vtkProximityField> field;
  field->SetRenderer(renderer);
  field->SetNearValue(8.0);
  field->Update();
  if (!style->SetViscosityField(field->GetOutput(), "Viscosity"))
  {
    std::fprintf(stderr, "PhysicalCamera: the viscosity field was refused\n");
  }

  // A 6-DOF device, if there is one (it keeps looking: plug it in later).
  vtkNew<vtkSpaceballDevice> device;
  device->Open();
  style->AddInputSource(device);

  interactor->Initialize();
  // --seconds: a timer of its own ends the event loop (the style and the
  // device have timers too, told apart by their ids).
  int quitTimer = 0;
  vtkNew<vtkCallbackCommand> quit;
  quit->SetClientData(&quitTimer);
  quit->SetCallback([](vtkObject* caller, unsigned long, void* client, void* id)
    {
      if (id && *static_cast<int*>(id) == *static_cast<int*>(client))
      {
        static_cast<vtkRenderWindowInteractor*>(caller)->TerminateApp();
      }
    });
  if (seconds > 0.0)
  {
    interactor->AddObserver(vtkCommand::TimerEvent, quit);
    quitTimer = interactor->CreateOneShotTimer(static_cast<unsigned long>(1000.0 * seconds));
  }
  window->Render();
  interactor->Start();
  std::printf("PhysicalCamera: closed; %s\n",
    device->IsConnected() ? device->GetDeviceName() : "no 6-DOF device");
  return 0;
}

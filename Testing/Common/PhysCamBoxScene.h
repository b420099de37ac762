// SPDX-License-Identifier: BSD-3-Clause
// The vtk tests' scene: a renderer with a 10 x 4 x 4 box at the origin
// (diagonal 12; its +z face at z = 2) and a camera at z = 20 looking down -z
// at it, and the physical camera's style on that renderer.
#ifndef PhysCamBoxScene_h
#define PhysCamBoxScene_h

#include "vtkInteractorStylePhysicalCamera.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"

struct BoxScene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkInteractorStylePhysicalCamera> Style;

  BoxScene()
  {
    vtkNew<vtkCubeSource> box;
    box->SetXLength(10.0);
    box->SetYLength(4.0);
    box->SetZLength(4.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(box->GetOutputPort());
    this->Actor->SetMapper(mapper);
    this->Renderer->AddActor(this->Actor);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.0, 0.0, 20.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    this->Style->SetDefaultRenderer(this->Renderer);
  }
  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysicalCameraInputSource.h"

#include <limits>

vtkPhysicalCameraInputSource::vtkPhysicalCameraInputSource()
  : StepTime(std::numeric_limits<double>::quiet_NaN())
{
}

vtkPhysicalCameraInputSource::~vtkPhysicalCameraInputSource() = default;

bool vtkPhysicalCameraInputSource::IsActive()
{
  return false;
}

bool vtkPhysicalCameraInputSource::GetEmitsTDxEvents()
{
  return false;
}

void vtkPhysicalCameraInputSource::SetInteractor(vtkRenderWindowInteractor*) {}

double vtkPhysicalCameraInputSource::GetStepTime()
{
  return this->StepTime;
}

void vtkPhysicalCameraInputSource::SetStepTime(double steadySeconds)
{
  this->StepTime = steadySeconds;
}

int vtkPhysicalCameraInputSource::GetNumberOfSamplers()
{
  return this->Samplers;
}

void vtkPhysicalCameraInputSource::AddSampler()
{
  ++this->Samplers;
}

void vtkPhysicalCameraInputSource::RemoveSampler()
{
  if (this->Samplers > 0)
  {
    --this->Samplers;
  }
}

void vtkPhysicalCameraInputSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Samplers: " << this->Samplers << "\n";
  os << indent << "StepTime: " << this->StepTime << "\n";
  os << indent << "EmitsTDxEvents: " << (this->GetEmitsTDxEvents() ? "on" : "off") << "\n";
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysCamCollisionScene.h"

#include "vtkProximityField.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkMapper.h"
#include "vtkPointData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

namespace physcam
{

CollisionScene::CollisionScene() = default;

CollisionScene::~CollisionScene() = default;

std::string CollisionScene::SetField(vtkImageData* image, const char* arrayName)
{
  if (!image)
  {
    this->Image = nullptr;
    this->Array.clear();
    this->Given.reset();
    return {};
  }
  auto field = std::make_shared<ScalarField>();
  // A distance sampled as the parameter fields are; signed (negative inside) or not.
  field->AllowNegative = true;
  const std::string error = FieldFromImage(image, arrayName, *field);
  if (!error.empty())
  {
    return error;
  }
  this->Image = image;
  this->Array = arrayName;
  this->Given = field;
  this->Taken.Record(image, arrayName);
  return {};
}

void CollisionScene::SetFromScene(bool on)
{
  this->FromScene = on;
  if (!on)
  {
    this->Computed.reset();
    this->Signature.clear();
  }
}

std::vector<std::uintptr_t> CollisionScene::SceneSignature(vtkRenderer* renderer)
{
  std::vector<std::uintptr_t> signature;
  vtkPropCollection* props = renderer ? renderer->GetViewProps() : nullptr;
  if (!props)
  {
    return signature;
  }
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !actor->GetVisibility() || !actor->GetMapper())
    {
      continue;
    }
    vtkMapper* mapper = actor->GetMapper();
    vtkDataObject* input = mapper->GetInputDataObject(0, 0);
    signature.push_back(reinterpret_cast<std::uintptr_t>(actor));
    signature.push_back(static_cast<std::uintptr_t>(actor->GetMTime()));
    signature.push_back(static_cast<std::uintptr_t>(mapper->GetMTime()));
    signature.push_back(static_cast<std::uintptr_t>(input ? input->GetMTime() : 0));
  }
  return signature;
}

std::shared_ptr<const ScalarField> CollisionScene::Update(vtkRenderer* renderer,
  const double eye[3], double voxelSize, vtkObject* reporter, std::string& error)
{
  error.clear();
  if (this->Image)
  {
    if (this->Taken.Changed(this->Image, this->Array.c_str()))
    {
      auto field = std::make_shared<ScalarField>();
      field->AllowNegative = true;
      const std::string problem = FieldFromImage(this->Image, this->Array.c_str(), *field);
      this->Taken.Record(this->Image, this->Array.c_str());
      if (!problem.empty())
      {
        error = "the collision field changed and is refused: " + problem +
          "; the last good one is kept";
      }
      else
      {
        this->Given = field;
      }
    }
    return this->Given;
  }
  if (!this->FromScene || !renderer)
  {
    return nullptr;
  }
  std::vector<std::uintptr_t> signature = SceneSignature(renderer);
  if (signature.empty())
  {
    this->Computed.reset();
    this->Signature.clear();
    return nullptr;
  }
  // The grid: the visible bounds and the eye, grown by twice the body's
  // diameter (at least 5% of the diagonal). Beyond it the field is its
  // border's value, at least that margin, so a body out there is free.
  if (this->Computed && signature == this->Signature && voxelSize == this->BuiltVoxel)
  {
    return this->Computed; // the actors as they were: no bounds to compute on every tick
  }
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    bounds[2 * i] = std::min(bounds[2 * i], eye[i]);
    bounds[2 * i + 1] = std::max(bounds[2 * i + 1], eye[i]);
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double voxel = std::max(voxelSize, diagonal / 256.0);
  const double margin = std::max(0.05 * diagonal, 8.0 * voxelSize);
  for (int i = 0; i < 3; ++i)
  {
    bounds[2 * i] -= margin;
    bounds[2 * i + 1] += margin;
  }
  this->Signature = signature;
  this->BuiltVoxel = voxelSize;
  this->Proximity->SetRenderer(renderer);
  this->Proximity->SetModelBounds(bounds);
  this->Proximity->SetPadding(0.0);
  this->Proximity->SetVoxelSize(voxel);
  // Exact where the body can be: within its radius (twice voxelSize, which
  // the style asks for as half of it) and a cell.
  this->Proximity->SetExactBand(2.0 * voxelSize + voxel);
  // The progress of the computation, as the reporter's own.
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(reporter);
  forward->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    if (client)
    {
      static_cast<vtkObject*>(client)->InvokeEvent(vtkCommand::ProgressEvent, data);
    }
  });
  const unsigned long tag = this->Proximity->AddObserver(vtkCommand::ProgressEvent, forward);
  this->Proximity->Modified();
  this->Proximity->Update();
  this->Proximity->RemoveObserver(tag);
  ++this->Builds;
  // The field owns a copy of the values: the filter's output is replaced
  // when it runs again.
  vtkImageData* out = this->Proximity->GetOutput();
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (out)
  {
    image->DeepCopy(out);
  }
  auto field = std::make_shared<ScalarField>();
  field->AllowNegative = true;
  const std::string problem = out && image->GetPointData()->GetArray("Distance")
    ? FieldFromImage(image, "Distance", *field)
    : std::string("the scene's distance could not be computed");
  if (!problem.empty())
  {
    error = "collision with the scene: " + problem;
    this->Computed.reset();
    return nullptr;
  }
  this->Computed = field;
  return this->Computed;
}

} // namespace physcam

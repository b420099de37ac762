// SPDX-License-Identifier: BSD-3-Clause
// The camera's body through the vtk classes: collision with the renderer's
// actors and with a given field, the contact event and state, the body's
// parameters in the presets and the file, and what is refused.
#include "ErrorCapture.h"
#include "PhysCamBoxScene.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkProximityField.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkPlaneSource.h"
#include "vtkSphereSource.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
// The box and the camera looking at it (PhysCamBoxScene.h), with the
// style's contact and progress events counted.
struct ContactScene : BoxScene
{
  int Contacts = 0;
  int Progress = 0;
  double Normal[3] = { 0, 0, 0 };

  ContactScene()
  {
    vtkNew<vtkCallbackCommand> contact;
    contact->SetClientData(this);
    contact->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
      auto* self = static_cast<ContactScene*>(client);
      ++self->Contacts;
      const double* n = static_cast<const double*>(data);
      for (int i = 0; i < 3; ++i)
      {
        self->Normal[i] = n[i];
      }
    });
    this->Style->AddObserver(vtkInteractorStylePhysicalCamera::ContactEvent, contact);
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(this);
    progress->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      ++static_cast<ContactScene*>(client)->Progress;
    });
    this->Style->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  double Z() { return this->Renderer->GetActiveCamera()->GetPosition()[2]; }
};
} // namespace

// Pushed at the box from 18 m away, at a terminal speed of 3 m/s (velocity
// control, F/k), the body of radius 1 stops with its centre 1 from the face
// z = 2: z = 3. The face is a plane, whose distance is linear, so the
// trilinear field is exact there (it is in the exact band: radius + a cell)
// and the stop is exact up to the contact's rounding (1e-6 r).
TEST(Body, StopsAtTheActorsOfTheScene)
{
  ContactScene s;
  ASSERT_TRUE(s.Style->Advance(0.0));
  vtkPhysicalCameraParameters* p = s.Style->GetParameters();
  p->ApplyPreset("velocity");
  p->SetCollisionRadius(1.0);
  s.Style->SetCollideWithScene(true);
  EXPECT_TRUE(s.Style->GetCollideWithScene());
  s.Style->SetDrivingForce(0.0, 0.0, -3.0 * p->GetViscousFriction()[2]);
  ASSERT_TRUE(s.Style->Advance(10.0));
  EXPECT_NEAR(s.Z(), 3.0, 1e-5);
  EXPECT_TRUE(s.Style->GetInContact());
  EXPECT_EQ(s.Contacts, 1) << "one contact began";
  EXPECT_NEAR(s.Normal[2], 1.0, 1e-6) << "the face's normal, +z";
  EXPECT_GT(s.Progress, 0) << "the scene's field reported its progress";
  // Pushing on keeps it there (no second event: the contact goes on).
  ASSERT_TRUE(s.Style->Advance(2.0));
  EXPECT_NEAR(s.Z(), 3.0, 1e-5);
  EXPECT_EQ(s.Contacts, 1);

  // The actor moves back 1: the field is computed again and the body follows.
  s.Actor->SetPosition(0.0, 0.0, -1.0);
  ASSERT_TRUE(s.Style->Advance(3.0));
  EXPECT_NEAR(s.Z(), 2.0, 1e-5);
  // Hidden, it is no obstacle: the camera goes on into the box.
  s.Actor->VisibilityOff();
  ASSERT_TRUE(s.Style->Advance(1.0));
  EXPECT_LT(s.Z(), 0.0);
  EXPECT_FALSE(s.Style->GetInContact());
}

// A field given by the application: vtkProximityField's Distance array of the
// same box. Refused images (a 2D image, no such array, two components) name
// what is wrong and keep the field there was.
// A collision field is exact only within its band: SetCollisionField warns
// when the band is narrower than the body's radius plus two cell diagonals
// (and takes the field all the same), and says nothing of a band that holds.
TEST(Body, ACollisionFieldNarrowerThanTheBodyIsToldOf)
{
  ContactScene s;
  s.Style->GetParameters()->SetCollisionRadius(0.5);
  vtkNew<vtkCubeSource> box;
  const auto fieldWithBand = [&box](double band)
  {
    auto field = vtkSmartPointer<vtkProximityField>::New();
    field->SetInputConnection(box->GetOutputPort());
    field->SetVoxelSize(0.25);
    field->SetExactBand(band);
    field->Update();
    return field;
  };
  std::vector<std::string> warnings;
  vtkNew<vtkCallbackCommand> told;
  told->SetClientData(&warnings);
  told->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    { static_cast<std::vector<std::string>*>(client)->emplace_back(static_cast<const char*>(call)); });
  s.Style->GetController()->AddObserver(vtkCommand::WarningEvent, told);
  // The default band, 3 cells (0.75), is below 0.5 + 2 · 0.433 = 1.366.
  const auto narrow = fieldWithBand(0.0);
  EXPECT_TRUE(s.Style->SetCollisionField(narrow->GetOutput(), "Distance"));
  EXPECT_EQ(s.Style->GetCollisionField(), narrow->GetOutput());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("exact band, 0.75,"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("SetExactBand(1.366"), std::string::npos) << warnings[0];
  // A band of the radius and two diagonals: nothing to say.
  const auto wide = fieldWithBand(0.5 + 2.0 * std::sqrt(3.0) * 0.25);
  EXPECT_TRUE(s.Style->SetCollisionField(wide->GetOutput(), "Distance"));
  EXPECT_EQ(warnings.size(), 1u);
  // A field of the user's own (no band recorded): nothing to say either.
  vtkNew<vtkImageData> own;
  own->DeepCopy(wide->GetOutput());
  own->GetFieldData()->Initialize();
  EXPECT_TRUE(s.Style->SetCollisionField(own, "Distance"));
  EXPECT_EQ(warnings.size(), 1u);
  // A user's "ExactBand" that is no band (NaN, infinite, three of them, a
  // denormal): taken, and only the band below the body is told of.
  const double bands[4][3] = { { std::nan(""), 0.0, 0.0 }, { HUGE_VAL, 0.0, 0.0 },
    { 9.0, 9.0, 9.0 }, { 4.9e-324, 0.0, 0.0 } };
  const int tuples[4] = { 1, 1, 3, 1 };
  for (int c = 0; c < 4; ++c)
  {
    vtkNew<vtkImageData> hostile;
    hostile->DeepCopy(wide->GetOutput());
    vtkNew<vtkDoubleArray> band;
    band->SetName("ExactBand");
    for (int t = 0; t < tuples[c]; ++t)
    {
      band->InsertNextValue(bands[c][t]);
    }
    hostile->GetFieldData()->Initialize();
    hostile->GetFieldData()->AddArray(band);
    EXPECT_TRUE(s.Style->SetCollisionField(hostile, "Distance")) << "case " << c;
    EXPECT_EQ(warnings.size(), c < 3 ? 1u : 2u) << "case " << c;
  }
}

TEST(Body, AGivenFieldAndWhatIsRefused)
{
  ContactScene s;
  vtkNew<vtkCubeSource> box;
  box->SetXLength(10.0);
  box->SetYLength(4.0);
  box->SetZLength(4.0);
  vtkNew<vtkProximityField> field;
  field->SetInputConnection(box->GetOutputPort());
  field->SetModelBounds(-8.0, 8.0, -5.0, 5.0, -4.0, 24.0);
  field->SetPadding(0.0);
  field->SetVoxelSize(0.25);
  field->SetExactBand(1.5);
  field->Update();
  ErrorCapture errors(s.Style);
  ASSERT_TRUE(s.Style->SetCollisionField(field->GetOutput(), "Distance"));
  EXPECT_EQ(s.Style->GetCollisionField(), field->GetOutput());

  vtkNew<vtkImageData> flat;
  flat->SetDimensions(4, 4, 1);
  flat->AllocateScalars(VTK_DOUBLE, 1);
  EXPECT_FALSE(s.Style->SetCollisionField(flat, "ImageScalars"));
  EXPECT_TRUE(errors.LastContains({ "SetCollisionField", "2-dimensional" })) << errors.Last();
  EXPECT_FALSE(s.Style->SetCollisionField(field->GetOutput(), "Nothing"));
  EXPECT_TRUE(errors.LastContains({ "SetCollisionField", "Nothing" })) << errors.Last();
  vtkNew<vtkImageData> pairs;
  pairs->SetDimensions(4, 4, 4);
  pairs->AllocateScalars(VTK_DOUBLE, 2);
  EXPECT_FALSE(s.Style->SetCollisionField(pairs, "ImageScalars"));
  EXPECT_TRUE(errors.LastContains({ "SetCollisionField", "component" })) << errors.Last();
  EXPECT_EQ(s.Style->GetCollisionField(), field->GetOutput()) << "the good one is kept";

  ASSERT_TRUE(s.Style->Advance(0.0));
  vtkPhysicalCameraParameters* p = s.Style->GetParameters();
  p->ApplyPreset("velocity");
  p->SetCollisionRadius(0.5);
  s.Style->SetDrivingForce(0.0, 0.0, -3.0 * p->GetViscousFriction()[2]);
  ASSERT_TRUE(s.Style->Advance(10.0));
  EXPECT_NEAR(s.Z(), 2.5, 1e-5);

  // A NaN written into the field behind its back: noticed, refused, the last
  // good field kept (the body still stops).
  vtkDataArray* d = field->GetOutput()->GetPointData()->GetArray("Distance");
  d->SetTuple1(3, std::nan(""));
  d->Modified();
  const std::size_t before = errors.Count();
  ASSERT_TRUE(s.Style->Advance(1.0));
  EXPECT_GT(errors.Count(), before);
  EXPECT_TRUE(errors.LastContains({ "collision field", "nan" })) << errors.Last();
  EXPECT_NEAR(s.Z(), 2.5, 1e-5);
}

// The presets: walk has a body on legs, scaled to the scene (0.25 m of
// radius, 1.7 m eye, 0.35 m steps and 9.81 m/s² in a 25 m scene); the
// flying vehicle and explore collide without gravity; velocity has none.
// Saved and loaded, the body comes back; out of range, it is refused.
TEST(Body, PresetsFileAndRefusals)
{
  vtkNew<vtkPhysicalCameraParameters> p;
  p->SetCharacteristicLength(50.0);
  ASSERT_TRUE(p->ApplyPreset("walk"));
  EXPECT_DOUBLE_EQ(p->GetCollisionRadius(), 0.5);
  EXPECT_DOUBLE_EQ(p->GetEyeHeight(), 3.4);
  EXPECT_DOUBLE_EQ(p->GetStepHeight(), 0.7);
  EXPECT_DOUBLE_EQ(p->GetGravity(), 2.0 * 9.81);
  EXPECT_GT(p->GetLegFrequency(), 0.0);
  ASSERT_TRUE(p->ApplyPreset("flying-vehicle"));
  EXPECT_GT(p->GetCollisionRadius(), 0.0);
  EXPECT_EQ(p->GetGravity(), 0.0);
  ASSERT_TRUE(p->ApplyPreset("explore"));
  EXPECT_GT(p->GetCollisionRadius(), 0.0);
  ASSERT_TRUE(p->ApplyPreset("velocity"));
  EXPECT_EQ(p->GetCollisionRadius(), 0.0);

  ASSERT_TRUE(p->ApplyPreset("walk"));
  p->SetWallFriction(0.3);
  const std::string path = std::string(PHYSCAM_TEST_OUTPUT_DIR) + "/body.json";
  ASSERT_TRUE(p->Save(path.c_str()));
  vtkNew<vtkPhysicalCameraParameters> q;
  ASSERT_TRUE(q->Load(path.c_str()));
  EXPECT_EQ(q->GetWallFriction(), 0.3);
  EXPECT_EQ(q->GetEyeHeight(), p->GetEyeHeight());
  EXPECT_EQ(q->GetGravity(), p->GetGravity());

  ErrorCapture errors(q);
  q->SetCollisionRadius(-1.0);
  EXPECT_TRUE(errors.LastContains({ "SetCollisionRadius", "CollisionRadius = -1" })) << errors.Last();
  q->SetGravity(std::nan(""));
  EXPECT_TRUE(errors.LastContains({ "SetGravity", "nan" })) << errors.Last();
  q->SetStepHeight(10.0);
  EXPECT_TRUE(errors.LastContains({ "SetStepHeight", "EyeHeight" })) << errors.Last();
  q->SetLegFrequency(0.0);
  EXPECT_TRUE(errors.LastContains({ "SetLegFrequency" })) << errors.Last();
  EXPECT_EQ(q->GetStepHeight(), p->GetStepHeight()) << "the refused values changed nothing";
  EXPECT_EQ(q->GetGravity(), p->GetGravity());
}

// Falling is not rest: a walker dropped above the box's top (no floor within
// reach at first) keeps the camera moving until it stands on it, at its eye
// height above the top (y = 2).
TEST(Body, FallingIsNotRest)
{
  ContactScene s;
  s.Renderer->GetActiveCamera()->SetPosition(0.0, 8.0, 0.0);
  s.Renderer->GetActiveCamera()->SetFocalPoint(0.0, 8.0, -1.0);
  ASSERT_TRUE(s.Style->Advance(0.0));
  vtkPhysicalCameraParameters* p = s.Style->GetParameters();
  p->ApplyPreset("walk");
  s.Style->SetCollideWithScene(true);
  ASSERT_TRUE(s.Style->Advance(0.01));
  EXPECT_FALSE(s.Style->GetOnFloor());
  EXPECT_FALSE(s.Style->IsAtRest());
  ASSERT_TRUE(s.Style->Advance(5.0));
  EXPECT_TRUE(s.Style->GetOnFloor());
  EXPECT_NEAR(s.Renderer->GetActiveCamera()->GetPosition()[1], 2.0 + p->GetEyeHeight(), 1e-4);
  EXPECT_NEAR(s.Style->GetFloorDistance(), p->GetEyeHeight(), 1e-4);
  EXPECT_TRUE(s.Style->IsAtRest());
}

// vtkProximityField's signed distance: a sphere of radius 1 (vtkSphereSource,
// closed) is about -1 at its centre (a facet spans π/32 of longitude and π/31
// of latitude, so its plane is inside the sphere by at most
// (1 - cos(π/32)) + (1 - cos(π/31)) = 0.0099) and +|x| - 1 outside; a box of
// vtkCubeSource (faces with their own corners) is closed once its corners
// are joined; a plane is open and refused with what is wrong.
TEST(Body, SignedProximityField)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkProximityField> field;
  field->SetInputConnection(sphere->GetOutputPort());
  field->SetSigned(true);
  field->SetDimensions(41, 41, 41);
  field->Update();
  vtkImageData* out = field->GetOutput();
  vtkDataArray* d = out->GetPointData()->GetArray("Distance");
  ASSERT_NE(d, nullptr);
  double centre[3] = { 0.0, 0.0, 0.0 };
  const vtkIdType c = out->FindPoint(centre);
  EXPECT_NEAR(d->GetTuple1(c), -1.0, 0.0099);
  int inside = 0, outside = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    if (std::fabs(r - 1.0) > 0.05)
    {
      EXPECT_EQ(d->GetTuple1(i) < 0.0, r < 1.0) << "at radius " << r;
      (r < 1.0 ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);

  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkProximityField> boxField;
  boxField->SetInputConnection(cube->GetOutputPort());
  boxField->SignedOn();
  boxField->SetDimensions(21, 21, 21);
  boxField->Update();
  double origin[3] = { 0.0, 0.0, 0.0 };
  vtkImageData* box = boxField->GetOutput();
  EXPECT_NEAR(box->GetPointData()->GetArray("Distance")->GetTuple1(box->FindPoint(origin)), -0.5,
    1e-6);

  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkProximityField> open;
  open->SetInputConnection(plane->GetOutputPort());
  open->SignedOn();
  ErrorCapture errors(open);
  open->Update();
  EXPECT_TRUE(errors.LastContains({ "signed distance is refused", "not closed", "edges" }))
    << errors.Last();
}

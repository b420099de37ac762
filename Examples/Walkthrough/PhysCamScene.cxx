// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamScene.h"
#include "PhysCamBuilding.h"
#include "PhysCamErrorText.h"
#include "PhysCamFiles.h"
#include "PhysCamMemory.h"
#include "PhysCamParameterFile.h"
#include "PhysCamProgress.h"

#include "vtk3DSImporter.h"
#include "vtkActor.h"
#include "vtkProximityField.h"
#include "vtkActorCollection.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGLTFImporter.h"
#include "vtkImageData.h"
#include "vtkImporter.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOBJImporter.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProbeFilter.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVRMLImporter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#ifndef PHYSCAM_SOURCE_DATA_DIR
#define PHYSCAM_SOURCE_DATA_DIR ""
#endif

namespace physcam
{
namespace walkthrough
{
namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool EndsWith(const std::string& s, const char* suffix)
{
  const std::string t(suffix);
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

bool IsFile(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// A volume's transfer functions, from its histogram: transparent up to the
// threshold that best separates background from object (Otsu's), then rising
// in opacity and from deep red through tan to white up to the 99.5th
// percentile: soft tissue shows as a veil, dense matter denser, and what is
// inside stays visible through it.
void MakeTransferFunctions(vtkDataArray* scalars, vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, double range[2])
{
  scalars->GetRange(range, 0);
  const double lo = range[0], hi = range[1] > range[0] ? range[1] : range[0] + 1.0;
  const int bins = 256;
  std::vector<double> histogram(bins, 0.0);
  const vtkIdType n = scalars->GetNumberOfTuples();
  const vtkIdType stride = std::max<vtkIdType>(1, n / 2000000); // a sample is enough
  double count = 0.0;
  for (vtkIdType i = 0; i < n; i += stride)
  {
    const double v = scalars->GetComponent(i, 0);
    if (std::isfinite(v))
    {
      const int b = std::min(bins - 1, std::max(0, static_cast<int>((v - lo) / (hi - lo) * bins)));
      histogram[b] += 1.0;
      count += 1.0;
    }
  }
  // Otsu's threshold: the split that maximizes the between-class variance.
  double total = 0.0;
  for (int b = 0; b < bins; ++b)
  {
    total += b * histogram[b];
  }
  double weight = 0.0, sum = 0.0, best = -1.0;
  int threshold = 0;
  for (int b = 0; b < bins; ++b)
  {
    weight += histogram[b];
    if (weight <= 0.0 || weight >= count)
    {
      continue;
    }
    sum += b * histogram[b];
    const double m0 = sum / weight, m1 = (total - sum) / (count - weight);
    const double between = weight * (count - weight) * (m0 - m1) * (m0 - m1);
    if (between > best)
    {
      best = between;
      threshold = b;
    }
  }
  double cumulative = 0.0;
  int top = bins - 1;
  for (int b = 0; b < bins; ++b)
  {
    cumulative += histogram[b];
    if (cumulative >= 0.995 * count)
    {
      top = b;
      break;
    }
  }
  const double t = lo + (threshold + 1.0) * (hi - lo) / bins;
  double h = lo + (top + 1.0) * (hi - lo) / bins;
  if (h <= t)
  {
    h = hi > t ? hi : t + (hi - lo) / bins;
  }
  range[0] = t;
  range[1] = h;
  const double w = h - t;
  opacity->RemoveAllPoints();
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(t, 0.0);
  opacity->AddPoint(t + 0.1 * w, 0.03);
  opacity->AddPoint(t + 0.5 * w, 0.08);
  opacity->AddPoint(h, 0.25);
  opacity->AddPoint(std::max(h, hi), 0.25);
  color->RemoveAllPoints();
  color->AddRGBPoint(t, 0.55, 0.12, 0.08);
  color->AddRGBPoint(t + 0.3 * w, 0.85, 0.45, 0.3);
  color->AddRGBPoint(t + 0.7 * w, 0.95, 0.85, 0.7);
  color->AddRGBPoint(h, 1.0, 1.0, 1.0);
}

// A length for a message: three significant digits.
std::string FormatLength(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", v);
  return text;
}

// Looks at the middle of the bounds from the front (from +y, anterior in
// NIfTI's RAS frame, for volumes with z up; from +z with y up for the rest),
// far enough to see all of it. Returns what keeps the camera from flying
// through the scene, or "":
// - no extent (every point at one place);
// - a size beyond the camera's lengths (the characteristic length that
//   scales every preset, the body, the legs: up to 1e15 units);
// - a place so far from the origin for its size that a double no longer
//   resolves a millionth of the scene there. The camera's smallest moves
//   (a step of 1/120 s as it coasts to rest) are of that order, and smaller
//   ones are lost in the sum: a scene 1 700 units across at 1e17 (positions
//   16 units apart) left the camera where it was at 300 units/s.
std::string FrameCamera(vtkRenderer* renderer, const double bounds[6], bool zUp)
{
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(diagonal > 0.0))
  {
    return "has no extent: all its points are at one place";
  }
  if (!physcam::ValidCharacteristicLength(diagonal))
  {
    return "is " + FormatLength(diagonal) +
      " units across, beyond the 1e15 units that the camera's lengths reach: scale it down "
      "(for example from metres into kilometres)";
  }
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double far = std::max({ std::abs(bounds[0]), std::abs(bounds[1]), std::abs(bounds[2]),
    std::abs(bounds[3]), std::abs(bounds[4]), std::abs(bounds[5]) });
  const double resolution = std::nextafter(far, std::numeric_limits<double>::infinity()) - far;
  if (!(resolution <= 1e-6 * diagonal))
  {
    return "lies " + FormatLength(far) + " units from the origin and is " +
      FormatLength(diagonal) + " across: there positions are " + FormatLength(resolution) +
      " units apart, too coarse for the camera's smallest moves (a millionth of the scene); "
      "move it nearer the origin";
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  // Set back by the scene's size, which the coordinates resolve (a step of 1
  // would be lost on a coordinate beyond 2^53).
  if (zUp)
  {
    camera->SetPosition(c[0], c[1] + diagonal, c[2]);
    camera->SetViewUp(0.0, 0.0, 1.0);
  }
  else
  {
    camera->SetPosition(c[0], c[1], c[2] + diagonal);
    camera->SetViewUp(0.0, 1.0, 0.0);
  }
  camera->SetViewAngle(30.0);
  renderer->ResetCamera(bounds);
  return "";
}

std::string LoadVolume(const std::string& file, const std::string& name, vtkRenderer* renderer,
  Scene& scene)
{
  ErrorText errors;
  vtkSmartPointer<vtkImageData> image;
  vtkSmartPointer<vtkMatrix4x4> orientation;
  if (EndsWith(name, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    errors.Watch(reader, true);
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    vtkNew<vtkNIFTIImageReader> reader;
    errors.Watch(reader, true);
    if (!reader->CanReadFile(file.c_str()))
    {
      return "'" + file + "' is not a NIfTI file";
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
    scene.LengthUnit = "mm";
    // The scanner's frame (RAS, millimetres): the sform, else the qform.
    if (reader->GetSFormMatrix())
    {
      orientation = reader->GetSFormMatrix();
    }
    else if (reader->GetQFormMatrix())
    {
      orientation = reader->GetQFormMatrix();
    }
  }
  else
  {
    vtkNew<vtkMetaImageReader> reader;
    errors.Watch(reader, true);
    if (!reader->CanReadFile(file.c_str()))
    {
      return "'" + file + "' is not a MetaImage file";
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return "'" + file + "' holds no volume (unreadable or empty)" + errors.Reason();
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return "'" + file + "' is a " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
      " x " + std::to_string(dims[2]) + " image, not a volume";
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    // A .vti whose arrays are not marked as scalars: its first array will do.
    scalars = image->GetPointData()->GetArray(0);
    if (scalars)
    {
      image->GetPointData()->SetActiveScalars(scalars->GetName());
    }
  }
  if (!scalars)
  {
    return "'" + file + "' is a volume with no scalars to render";
  }
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  double window[2];
  MakeTransferFunctions(scalars, color, opacity, window);
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendModeToComposite();
  // While the camera moves the window asks for the interactor's desired
  // update rate, and the mapper samples more coarsely to keep it
  // (InteractiveAdjustSampleDistances, on by default); at rest, one sample
  // a voxel.
  mapper->InteractiveAdjustSampleDistancesOn();
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
  double spacing[3];
  image->GetSpacing(spacing);
  const double voxel = std::min({ spacing[0], spacing[1], spacing[2] });
  mapper->SetSampleDistance(static_cast<float>(voxel));
  property->SetScalarOpacityUnitDistance(2.0 * voxel);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  if (orientation)
  {
    volume->SetUserMatrix(orientation);
  }
  renderer->AddVolume(volume);
  double bounds[6];
  volume->GetBounds(bounds);
  const std::string framed = FrameCamera(renderer, bounds, true);
  if (!framed.empty())
  {
    renderer->RemoveVolume(volume);
    return "'" + file + "' " + framed;
  }
  scene.Kind = Scene::VOLUME;
  scene.WorldUp[0] = 0.0;
  scene.WorldUp[1] = 0.0;
  scene.WorldUp[2] = 1.0;
  scene.Volume = volume;
  // The image where the scene shows it, for its fields and walls: the
  // orientation (a rotation or reflection and a translation of the data's
  // coordinates) becomes its origin and direction matrix. The renderer keeps
  // the volume's user matrix.
  scene.Image = image;
  if (orientation)
  {
    auto placed = vtkSmartPointer<vtkImageData>::New();
    placed->ShallowCopy(image);
    double origin[3];
    image->GetOrigin(origin);
    double world[3];
    double direction[9];
    for (int r = 0; r < 3; ++r)
    {
      world[r] = orientation->GetElement(r, 3);
      for (int c = 0; c < 3; ++c)
      {
        world[r] += orientation->GetElement(r, c) * origin[c];
        direction[3 * r + c] = orientation->GetElement(r, c);
      }
    }
    // Orthogonal columns that are not of unit length (a matrix that also
    // scales the voxels): the scale goes into the spacing, the rest is a
    // rotation or reflection. A shear stays in the direction matrix, and the
    // volume's field then says why it cannot be made.
    double length[3];
    for (int c = 0; c < 3; ++c)
    {
      length[c] = std::sqrt(direction[c] * direction[c] + direction[3 + c] * direction[3 + c] +
        direction[6 + c] * direction[6 + c]);
    }
    bool orthogonal = length[0] > 0.0 && length[1] > 0.0 && length[2] > 0.0;
    for (int a = 0; a < 3 && orthogonal; ++a)
    {
      const int b = (a + 1) % 3;
      const double dot = direction[a] * direction[b] + direction[3 + a] * direction[3 + b] +
        direction[6 + a] * direction[6 + b];
      orthogonal = std::fabs(dot) <= 1e-9 * length[a] * length[b];
    }
    if (orthogonal)
    {
      double spacing[3];
      image->GetSpacing(spacing);
      for (int c = 0; c < 3; ++c)
      {
        spacing[c] *= length[c];
        for (int r = 0; r < 3; ++r)
        {
          direction[3 * r + c] /= length[c];
        }
      }
      placed->SetSpacing(spacing);
    }
    placed->SetOrigin(world);
    placed->SetDirectionMatrix(direction);
    scene.Image = placed;
  }
  scene.Description = "volume " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
    std::to_string(dims[2]) + " " + scalars->GetDataTypeAsString();
  return "";
}

// The materials of an OBJ file: the .mtl beside it, of the same name.
std::string MaterialsOf(const std::string& obj)
{
  return obj.substr(0, obj.size() - 4) + ".mtl";
}

std::string LoadImported(const std::string& file, const std::string& name, vtkRenderer* renderer,
  vtkRenderWindow* window, Scene& scene)
{
  ErrorText errors;
  vtkSmartPointer<vtkImporter> importer;
  if (EndsWith(name, ".obj"))
  {
    auto obj = vtkSmartPointer<vtkOBJImporter>::New();
    obj->SetFileName(file.c_str());
    obj->SetFileNameMTL(MaterialsOf(file).c_str());
    const std::size_t slash = file.find_last_of('/');
    obj->SetTexturePath(slash == std::string::npos ? "." : file.substr(0, slash + 1).c_str());
    importer = obj;
  }
  else if (EndsWith(name, ".gltf") || EndsWith(name, ".glb"))
  {
    auto gltf = vtkSmartPointer<vtkGLTFImporter>::New();
    gltf->SetFileName(file.c_str());
    importer = gltf;
  }
  else if (EndsWith(name, ".3ds"))
  {
    auto tds = vtkSmartPointer<vtk3DSImporter>::New();
    tds->SetFileName(file.c_str());
    tds->ComputeNormalsOn();
    importer = tds;
  }
  else
  {
    auto vrml = vtkSmartPointer<vtkVRMLImporter>::New();
    vrml->SetFileName(file.c_str());
    importer = vrml;
  }
  errors.Watch(importer, true);
  ReportProgress(importer, "reading " + file);
  // The importer adds to the window's first renderer: ours, which is there.
  const int before = renderer->GetActors()->GetNumberOfItems();
  importer->SetRenderWindow(window);
  importer->Update();
  vtkActorCollection* actors = renderer->GetActors();
  const int after = actors->GetNumberOfItems();
  vtkIdType cells = 0;
  std::string broken;
  actors->InitTraversal();
  for (int i = 0; i < after; ++i)
  {
    vtkActor* actor = actors->GetNextActor();
    if (i >= before && actor->GetMapper() && broken.empty())
    {
      // Cells that name points the part does not have crash VTK's filters:
      // checked before the mapper runs any.
      auto* input = vtkDataSet::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
      broken = vtkProximityField::CheckConnectivity(input);
      if (!broken.empty())
      {
        break;
      }
      actor->GetMapper()->Update();
      if (auto* data = vtkDataSet::SafeDownCast(actor->GetMapper()->GetInput()))
      {
        cells += data->GetNumberOfCells();
      }
    }
  }
  std::string refusal;
  if (after == before || cells == 0 || !broken.empty())
  {
    refusal = broken.empty()
      ? "'" + file + "' holds no geometry (unreadable or empty)" + errors.Reason()
      : "'" + file + "' is refused: " + broken;
  }
  else
  {
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    const std::string framed = FrameCamera(renderer, bounds, false);
    if (!framed.empty())
    {
      refusal = "'" + file + "' " + framed;
    }
  }
  if (!refusal.empty())
  {
    // Take back what it added, so that nothing half-read stays.
    std::vector<vtkActor*> added;
    actors->InitTraversal();
    for (int i = 0; i < after; ++i)
    {
      vtkActor* actor = actors->GetNextActor();
      if (i >= before)
      {
        added.push_back(actor);
      }
    }
    for (vtkActor* actor : added)
    {
      renderer->RemoveActor(actor);
    }
    return refusal;
  }
  scene.Kind = Scene::IMPORTED;
  scene.Description = "scene of " + std::to_string(after - before) + " parts, " +
    std::to_string(cells) + " cells";
  return "";
}

template <typename Reader>
vtkSmartPointer<vtkDataObject> ReadWith(const std::string& file, ErrorText& errors)
{
  vtkNew<Reader> reader;
  errors.Watch(reader, true);
  reader->SetFileName(file.c_str());
  ReportProgress(reader, "reading " + file);
  reader->Update();
  return reader->GetOutputDataObject(0);
}
} // namespace

const char* ReadableFormats()
{
  return ".vtp .vtu .vts .vtr .pvtp .pvtu .vtk .stl .ply .obj .gltf .glb .3ds .wrl "
         ".vti .nii .nii.gz .mha .mhd";
}

namespace
{
// The cells of in that lie wholly within box (xmin, xmax, ymin, ymax, zmin,
// zmax) into inside, the others into outside, in their order, with their
// cell data; both share in's points and point data.
void SplitCells(vtkPolyData* in, const double box[6], vtkSmartPointer<vtkPolyData>& outside,
  vtkSmartPointer<vtkPolyData>& inside)
{
  vtkSmartPointer<vtkPolyData> parts[2];
  vtkNew<vtkCellArray> polys[2];
  for (int k = 0; k < 2; ++k)
  {
    parts[k] = vtkSmartPointer<vtkPolyData>::New();
    parts[k]->SetPoints(in->GetPoints());
    parts[k]->GetPointData()->ShallowCopy(in->GetPointData());
    parts[k]->GetCellData()->CopyAllocate(in->GetCellData(), in->GetNumberOfCells());
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
  {
    in->GetCellPoints(c, ids);
    bool within = ids->GetNumberOfIds() > 0;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds() && within; ++i)
    {
      double x[3];
      in->GetPoint(ids->GetId(i), x);
      for (int a = 0; a < 3; ++a)
      {
        within = within && x[a] >= box[2 * a] && x[a] <= box[2 * a + 1];
      }
    }
    const int k = within ? 1 : 0;
    const vtkIdType added = polys[k]->InsertNextCell(ids);
    parts[k]->GetCellData()->CopyData(in->GetCellData(), c, added);
  }
  for (int k = 0; k < 2; ++k)
  {
    parts[k]->SetPolys(polys[k]);
    parts[k]->GetCellData()->Squeeze();
  }
  outside = parts[0];
  inside = parts[1];
}
} // namespace

std::string LoadBuilding(const std::string& dataFolder, vtkRenderer* renderer, Scene& scene)
{
  const std::string surface = dataFolder + "/building.vtp";
  const std::string field = dataFolder + "/building-viscosity.vti";
  ErrorText errors;
  vtkNew<vtkXMLPolyDataReader> reader;
  errors.Watch(reader, true);
  reader->SetFileName(surface.c_str());
  reader->Update();
  vtkPolyData* building = reader->GetOutput();
  if (!IsFile(surface) || building->GetNumberOfCells() == 0)
  {
    return "the building '" + surface + "' cannot be read" + errors.Reason() +
      "; physcam-make-data remakes it";
  }
  vtkNew<vtkXMLImageDataReader> fieldReader;
  errors.Watch(fieldReader, true);
  fieldReader->SetFileName(field.c_str());
  fieldReader->Update();
  vtkImageData* viscosity = fieldReader->GetOutput();
  if (!IsFile(field) || !viscosity->GetPointData()->GetArray("Viscosity"))
  {
    return "the viscosity field '" + field + "' cannot be read" + errors.Reason() +
      "; physcam-make-data remakes it";
  }
  // The sculpture is an actor of its own (a prop the camera's controller can
  // carry); the rest of the building another. Both are drawn as the one
  // building was: the same cells, colours and lighting.
  vtkSmartPointer<vtkPolyData> parts[2];
  SplitCells(building, SculptureBox, parts[0], parts[1]);
  for (vtkPolyData* part : { parts[0].Get(), parts[1].Get() })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(part);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    // Enough ambient light that walls seen edge-on under the headlight keep
    // their colour.
    actor->GetProperty()->SetAmbient(0.4);
    actor->GetProperty()->SetDiffuse(0.7);
    renderer->AddActor(actor);
    if (part == parts[1])
    {
      scene.Sculpture = actor;
    }
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  double position[3], focal[3], up[3];
  BuildingEntrance(position, focal, up);
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(up);
  camera->SetViewAngle(65.0);
  renderer->ResetCameraClippingRange();
  scene.Kind = Scene::BUILDING;
  scene.LengthUnit = "m";
  scene.CharacteristicLength = BuildingCharacteristicLength;
  scene.Description = "building, " + std::to_string(building->GetNumberOfCells()) + " polygons";
  scene.Viscosity = viscosity;
  scene.Collision = MakeBuildingCollision(building);
  return "";
}

std::string LoadFile(
  const std::string& file, vtkRenderer* renderer, vtkRenderWindow* window, Scene& scene)
{
  // Only a regular file is handed to a reader (a FIFO or a device would make
  // it wait or read for ever), and only one that fits in memory.
  const std::string unreadable = physcam::files::CheckRegularFile(
    file, physcam::AvailableMemoryBytes(), "a data file (the memory this machine has available)");
  if (!unreadable.empty())
  {
    return unreadable;
  }
  const std::string name = Lower(file);
  if (EndsWith(name, ".vti") || EndsWith(name, ".nii") || EndsWith(name, ".nii.gz") ||
    EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    return LoadVolume(file, name, renderer, scene);
  }
  // OBJ goes through the importer when it has materials, else the reader.
  if (EndsWith(name, ".gltf") || EndsWith(name, ".glb") || EndsWith(name, ".3ds") ||
    EndsWith(name, ".wrl") || (EndsWith(name, ".obj") && IsFile(MaterialsOf(file))))
  {
    return LoadImported(file, name, renderer, window, scene);
  }
  ErrorText errors;
  vtkSmartPointer<vtkDataObject> data;
  if (EndsWith(name, ".stl"))
  {
    data = ReadWith<vtkSTLReader>(file, errors);
  }
  else if (EndsWith(name, ".ply"))
  {
    data = ReadWith<vtkPLYReader>(file, errors);
  }
  else if (EndsWith(name, ".obj"))
  {
    data = ReadWith<vtkOBJReader>(file, errors);
  }
  else if (EndsWith(name, ".vtk"))
  {
    data = ReadWith<vtkDataSetReader>(file, errors);
  }
  else if (EndsWith(name, ".vtp") || EndsWith(name, ".vtu") || EndsWith(name, ".vts") ||
    EndsWith(name, ".vtr") || EndsWith(name, ".pvtp") || EndsWith(name, ".pvtu"))
  {
    data = ReadWith<vtkXMLGenericDataObjectReader>(file, errors);
  }
  else
  {
    return "'" + file + "' is not a format this program reads (" + ReadableFormats() + ")";
  }
  auto* dataset = vtkDataSet::SafeDownCast(data);
  if (!dataset || dataset->GetNumberOfPoints() == 0)
  {
    return "'" + file + "' holds no geometry (unreadable or empty)" + errors.Reason();
  }
  // Cells that name points the file does not have crash VTK's filters.
  const std::string broken = vtkProximityField::CheckConnectivity(dataset);
  if (!broken.empty())
  {
    return "'" + file + "' is refused: " + broken;
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(dataset);
  surface->Update();
  vtkSmartPointer<vtkPolyData> geometry = surface->GetOutput();
  if (geometry->GetNumberOfCells() == 0)
  {
    return "'" + file + "' has no surface to show";
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(geometry);
  // Colours the file gives (RGB arrays) are shown; other scalars are not
  // mapped through a lookup table the user did not choose.
  mapper->SetColorModeToDirectScalars();
  vtkDataArray* scalars = geometry->GetCellData()->GetScalars()
    ? geometry->GetCellData()->GetScalars()
    : geometry->GetPointData()->GetScalars();
  if (!scalars || scalars->GetDataType() != VTK_UNSIGNED_CHAR || scalars->GetNumberOfComponents() < 3)
  {
    mapper->ScalarVisibilityOff();
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.82, 0.75);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetSpecular(0.2);
  renderer->AddActor(actor);
  const std::string framed = FrameCamera(renderer, geometry->GetBounds(), false);
  if (!framed.empty())
  {
    renderer->RemoveActor(actor);
    return "'" + file + "' " + framed;
  }
  scene.Kind = Scene::SURFACE;
  scene.Description = "surface of " + std::to_string(geometry->GetNumberOfCells()) + " cells";
  return "";
}

std::string FindDataFolder(const char* argv0)
{
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("PHYSCAM_DATA_DIR"))
  {
    if (*env)
    {
      return env; // the user's choice, checked when it is read
    }
  }
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string program = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(argv0);
  const std::size_t slash = program.find_last_of('/');
  if (slash != std::string::npos)
  {
    candidates.push_back(program.substr(0, slash) + "/../share/physcam/Data");
  }
  candidates.push_back(PHYSCAM_SOURCE_DATA_DIR);
  for (const std::string& folder : candidates)
  {
    if (!folder.empty() && IsFile(folder + "/building.vtp"))
    {
      return folder;
    }
  }
  return "";
}

void ShowValuesAbove(Scene& scene, double iso)
{
  if (!scene.Volume || !scene.Image || !scene.Image->GetPointData()->GetScalars())
  {
    return;
  }
  // Opaque from a ramp over 8% of the data's range above iso: a sharper one
  // shows the ray caster's steps as rings, seen from a voxel or two away
  // inside a cavity.
  double range[2];
  scene.Image->GetPointData()->GetScalars()->GetRange(range, 0);
  const double ramp = 0.08 * (range[1] - range[0]);
  vtkPiecewiseFunction* opacity = scene.Volume->GetProperty()->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(std::min(range[0], iso), 0.0);
  opacity->AddPoint(iso, 0.0);
  opacity->AddPoint(iso + ramp, 0.9);
  opacity->AddPoint(std::max(range[1], iso + ramp), 0.9);
}

double DistanceAt(vtkImageData* field, const double point[3])
{
  vtkNew<vtkPoints> at;
  at->InsertNextPoint(point);
  vtkNew<vtkPolyData> probe;
  probe->SetPoints(at);
  vtkNew<vtkProbeFilter> sample;
  sample->SetInputData(probe);
  sample->SetSourceData(field);
  sample->Update();
  vtkDataArray* d = sample->GetOutput()->GetPointData()->GetArray("Distance");
  vtkDataArray* valid =
    sample->GetOutput()->GetPointData()->GetArray(sample->GetValidPointMaskArrayName());
  return d && valid && valid->GetTuple1(0) != 0.0 ? d->GetTuple1(0) : std::nan("");
}

} // namespace walkthrough
} // namespace physcam

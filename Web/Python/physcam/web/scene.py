"""What the web view shows: the built-in building, or a file the server was given.

``load_scene(renderer, path=None, field=True)`` fills the renderer and returns
a ``Scene``: the viscosity field and the body's collision field (or none),
the targets besides the camera (a flashlight, the atrium's sculpture), the
preset that suits it and what it is. Formats, as the walkthrough reads them:
surfaces (.vtp .vtu .vtk .stl .ply .obj), scenes (.gltf .glb .3ds .wrl),
volumes (.vti .nii .nii.gz .mha .mhd). A file that cannot be read raises
``SceneError`` with what was wrong. Only the server names files: the page
never does.
"""
import math
import os

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNIFTIImageReader
from vtkmodules.vtkIOLegacy import vtkDataSetReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader, vtkXMLImageDataReader, vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkColorTransferFunction,
    vtkLight,
    vtkPolyDataMapper,
    vtkVolume,
    vtkVolumeProperty,
)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper

from physcam import vtkPhysicalCameraParameters, vtkProximityField, vtkVolumeProximityField

# The box that holds the atrium's sculpture and nothing else of the building
# (PhysCamBuilding.h's SculptureBox): xmin, xmax, ymin, ymax, zmin, zmax.
SCULPTURE_BOX = (4.9, 6.1, -0.01, 2.1, -11.7, -10.3)
# Files bigger than this are refused before they are read (the walkthrough's bound).
MAX_FILE_BYTES = 4 << 30
SURFACES = (".vtp", ".vtu", ".vtk", ".vts", ".vtr", ".stl", ".ply", ".obj")
SCENES = (".gltf", ".glb", ".3ds", ".wrl")
VOLUMES = (".vti", ".nii", ".nii.gz", ".mha", ".mhd")


class SceneError(RuntimeError):
    """A scene that cannot be shown, with what was wrong."""


class Scene:
    def __init__(self, kind, name):
        self.kind = kind  # "building", "surface", "scene" or "volume"
        self.name = name
        self.viscosity = None  # a vtkImageData with "Viscosity", or None
        self.collision = None  # a vtkImageData with "Distance", or None
        self.inside_volume = False  # the viscosity field ends at the image: outside is air
        self.targets = []  # (name, light or prop) besides the camera, in the order T walks them
        self.flashlight = None
        self.preset = "velocity"
        self.characteristic_length = 0.0  # the scene's own size, m (0: from its bounds)
        self.length_unit = "units"  # the data's own length unit, as far as it is known


def find_data_folder():
    """The folder of the built-in building: PHYSCAM_DATA_DIR, the source tree's, the installed one."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [
        os.environ.get("PHYSCAM_DATA_DIR", ""),
        os.path.join(here, "..", "..", "..", "..", "Data"),  # Web/Python/physcam/web -> Data
    ]
    # The build tree's and the installed package's note of where the Data folder is.
    note = os.path.join(here, "data-folder")
    if os.path.isfile(note):
        with open(note) as f:
            candidates.append(f.read().strip())
    for folder in candidates:
        if folder and os.path.isfile(os.path.join(folder, "building.vtp")):
            return os.path.abspath(folder)
    raise SceneError("the built-in building is not found; set PHYSCAM_DATA_DIR to the Data folder")


def split_cells(building, box):
    """The cells wholly within box, and the others, in their order, sharing the points."""
    parts = []
    for _ in range(2):
        part = vtkPolyData()
        part.SetPoints(building.GetPoints())
        part.GetPointData().ShallowCopy(building.GetPointData())
        part.GetCellData().CopyAllocate(building.GetCellData(), building.GetNumberOfCells())
        parts.append((part, vtkCellArray()))
    ids = vtkIdList()
    for c in range(building.GetNumberOfCells()):
        building.GetCellPoints(c, ids)
        points = [building.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())]
        within = bool(points) and all(
            box[2 * a] <= x[a] <= box[2 * a + 1] for x in points for a in range(3))
        part, polys = parts[1 if within else 0]
        added = polys.InsertNextCell(ids)
        part.GetCellData().CopyData(building.GetCellData(), c, added)
    for part, polys in parts:
        part.SetPolys(polys)
        part.GetCellData().Squeeze()
    return parts[0][0], parts[1][0]


def make_flashlight(renderer):
    """A spot light, off until it is first taken (then in the hand, lighting ahead)."""
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(True)
    light.SetConeAngle(16.0)
    light.SetExponent(10.0)
    light.SetColor(1.0, 0.9, 0.7)
    light.SetIntensity(1.0)
    light.SwitchOff()
    renderer.AddLight(light)
    return light


def place_flashlight(light, camera, length):
    """The flashlight taken in hand: right of and below the eye (1.2 and 1.4 %
    of the scene's length: 30 cm and 35 cm in the building), lighting 20 % of
    it ahead, and switched on."""
    eye, focal, up = camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp()
    forward = [f - e for f, e in zip(focal, eye)]
    norm = math.sqrt(sum(x * x for x in forward)) or 1.0
    forward = [x / norm for x in forward]
    right = [forward[1] * up[2] - forward[2] * up[1], forward[2] * up[0] - forward[0] * up[2],
             forward[0] * up[1] - forward[1] * up[0]]
    light.SetPosition([e + 0.012 * length * r - 0.014 * length * u for e, r, u in zip(eye, right, up)])
    light.SetFocalPoint([e + 0.2 * length * f for e, f in zip(eye, forward)])
    light.SwitchOn()


class OrbitPreset:
    """The orbit preset while the orbit is the target (a walker's body would
    fight it), and the parameters as they were when it is let go, unless the
    user chose another metaphor meanwhile."""

    def __init__(self):
        self.before = None

    def follow(self, parameters, orbiting):
        """Applies or undoes the preset for a target change; True when the orbit just began."""
        if orbiting and self.before is None:
            self.before = vtkPhysicalCameraParameters()
            self.before.DeepCopy(parameters)
            parameters.ApplyPreset("orbit")
            return True
        if not orbiting and self.before is not None:
            if parameters.GetMetaphorName() == "orbit":
                parameters.DeepCopy(self.before)
            self.before = None
        return False


def regime_tags(controller):
    """Each axis's regime, translations then rotations: S static, D dynamic, - locked ("SSD SSS")."""
    p = controller.GetParameters()

    def regime(static, locked):
        return "-" if locked else ("S" if static else "D")

    return ("".join(regime(controller.GetTranslationStatic(a), p.IsTranslationConstrained(a)) for a in range(3))
            + " " + "".join(regime(controller.GetRotationStatic(a), p.IsRotationConstrained(a)) for a in range(3)))


def _surface_actor(renderer, data, colour=(0.85, 0.82, 0.75), cell_colours=False):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(data)
    if cell_colours:
        mapper.SetScalarModeToUseCellData()
        mapper.SetColorModeToDirectScalars()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetAmbient(0.4)
    actor.GetProperty().SetDiffuse(0.7)
    renderer.AddActor(actor)
    return actor


def building_collision(port):
    """The body's walls and floors in the building (the output port of its
    reader): the distance to it every 0.1 m over the building and the street
    before its door, exact within 0.6 m (the walker's body, 0.25 m, and two
    cell diagonals)."""
    collision = vtkProximityField()
    collision.SetInputConnection(port)
    collision.SetModelBounds(-11.0, 11.0, -0.5, 6.5, -21.0, 4.0)
    collision.SetPadding(0.0)
    collision.SetVoxelSize(0.1)
    collision.SetExactBand(0.6)
    collision.Update()
    return collision.GetOutput()


def load_building(renderer, field=True):
    data = find_data_folder()
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(data, "building.vtp"))
    reader.Update()
    if reader.GetOutput().GetNumberOfCells() == 0:
        raise SceneError("cannot read %s" % reader.GetFileName())
    scene = Scene("building", "the built-in building")
    scene.preset = "walk"
    # The presets fit the building's own size (PhysCamBuilding.h's
    # BuildingCharacteristicLength: walking at 1.5 m/s).
    scene.characteristic_length = 25.0
    scene.length_unit = "m"
    rest, sculpture = split_cells(reader.GetOutput(), SCULPTURE_BOX)
    _surface_actor(renderer, rest, cell_colours=True)
    sculpture_actor = _surface_actor(renderer, sculpture, cell_colours=True)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, 1.7, -0.8)  # inside the front door, at eye height
    camera.SetFocalPoint(0.0, 1.7, -5.8)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetViewAngle(65.0)
    scene.flashlight = make_flashlight(renderer)
    scene.targets = [("flashlight", scene.flashlight), ("sculpture", sculpture_actor)]
    if field:
        viscosity = vtkXMLImageDataReader()
        viscosity.SetFileName(os.path.join(data, "building-viscosity.vti"))
        viscosity.Update()
        scene.viscosity = viscosity.GetOutput()
        scene.collision = building_collision(reader.GetOutputPort())
    return scene


def _check_file(path):
    if not os.path.exists(path):
        raise SceneError("'%s' does not exist" % path)
    if not os.path.isfile(path):
        raise SceneError("'%s' is not a regular file (a folder, a FIFO or a device)" % path)
    size = os.path.getsize(path)
    if size == 0:
        raise SceneError("'%s' is an empty file" % path)
    if size > MAX_FILE_BYTES:
        raise SceneError("'%s' has %d bytes, more than the %d a scene may have" % (path, size, MAX_FILE_BYTES))
    if not os.access(path, os.R_OK):
        raise SceneError("'%s' cannot be read (permission denied)" % path)


def _kind_of(name):
    lower = name.lower()
    for kind, endings in (("volume", VOLUMES), ("scene", SCENES), ("surface", SURFACES)):
        if any(lower.endswith(e) for e in endings):
            return kind
    raise SceneError("'%s' is not a format the web view reads (%s)"
                     % (name, " ".join(SURFACES + SCENES + VOLUMES)))


def _read_surface(path):
    lower = path.lower()
    if lower.endswith(".stl"):
        reader = vtkSTLReader()
    elif lower.endswith(".ply"):
        reader = vtkPLYReader()
    elif lower.endswith(".obj"):
        reader = vtkOBJReader()
    elif lower.endswith(".vtk"):
        reader = vtkDataSetReader()
    else:
        reader = vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    reader.Update()
    output = reader.GetOutputDataObject(0)
    if output is None or output.GetNumberOfPoints() == 0:
        raise SceneError("'%s' holds no points that can be read" % path)
    surface = vtkGeometryFilter()
    surface.SetInputData(output)
    surface.Update()
    polydata = vtkPolyData()
    polydata.ShallowCopy(surface.GetOutput())
    return polydata


def _import_scene(path, renderer):
    lower = path.lower()
    if lower.endswith((".gltf", ".glb")):
        from vtkmodules.vtkIOImport import vtkGLTFImporter as Importer
    elif lower.endswith(".3ds"):
        from vtkmodules.vtkIOImport import vtk3DSImporter as Importer
    else:
        from vtkmodules.vtkIOImport import vtkVRMLImporter as Importer
    importer = Importer()
    importer.SetFileName(path)
    window = renderer.GetRenderWindow()
    importer.SetRenderWindow(window)
    importer.Update()
    if renderer.GetActors().GetNumberOfItems() == 0:
        raise SceneError("'%s' holds no surfaces that can be imported" % path)


def _read_volume(path):
    lower = path.lower()
    if lower.endswith(".vti"):
        reader = vtkXMLImageDataReader()
    elif lower.endswith((".nii", ".nii.gz")):
        reader = vtkNIFTIImageReader()
    else:
        reader = vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    if image.GetNumberOfPoints() == 0 or min(dims) < 2:
        raise SceneError("'%s' holds no volume that can be read (dimensions %s)" % (path, dims))
    scalars = image.GetPointData().GetScalars() or image.GetPointData().GetArray(0)
    if scalars is None:
        raise SceneError("'%s' is a volume with no scalars to render" % path)
    image.GetPointData().SetActiveScalars(scalars.GetName())
    return image, scalars


def _volume_prop(renderer, image, scalars):
    values = vtk_to_numpy(scalars)
    values = values.reshape(-1) if values.ndim == 1 else values[:, 0]
    values = values[np.isfinite(values)][:: max(1, values.size // 2000000)]
    lo, hi = float(values.min()), float(values.max())
    if hi <= lo:
        hi = lo + 1.0
    # What is visible: the brighter half of what is not background, up to
    # the top half per cent.
    background = np.percentile(values, 50.0)
    t = float(np.percentile(values[values > background], 30.0)) if np.any(values > background) else lo
    h = max(float(np.percentile(values, 99.5)), t + (hi - lo) / 256.0)
    w = h - t
    opacity = vtkPiecewiseFunction()
    for x, a in ((lo, 0.0), (t, 0.0), (t + 0.1 * w, 0.03), (t + 0.5 * w, 0.08), (h, 0.25), (max(h, hi), 0.25)):
        opacity.AddPoint(x, a)
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(t, 0.55, 0.12, 0.08)
    colour.AddRGBPoint(t + 0.3 * w, 0.85, 0.45, 0.3)
    colour.AddRGBPoint(h, 1.0, 0.95, 0.85)
    mapper = vtkSmartVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetBlendModeToComposite()
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    spacing = image.GetSpacing()
    voxel = min(spacing)
    mapper.SetSampleDistance(voxel)
    prop.SetScalarOpacityUnitDistance(2.0 * voxel)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer.AddVolume(volume)
    return opacity


def _front_view(renderer):
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.SetViewAngle(50.0)
    renderer.ResetCamera()


def load_file(renderer, path, field=True):
    """A surface, an imported scene or a volume from path, with its fields."""
    _check_file(path)
    kind = _kind_of(path)
    scene = Scene(kind, os.path.basename(path))
    if kind == "volume":
        image, scalars = _read_volume(path)
        opacity = _volume_prop(renderer, image, scalars)
        _front_view(renderer)
        if field:
            volume_field = vtkVolumeProximityField()
            volume_field.SetInputData(image)
            volume_field.SetOpacityFunction(opacity)
            volume_field.SetNearValue(6.0)
            volume_field.Update()
            output = volume_field.GetOutput()
            if output.GetPointData().GetArray("Viscosity") is not None:
                scene.viscosity = output
                scene.collision = output
                scene.inside_volume = True
        return scene
    if kind == "scene":
        _import_scene(path, renderer)
    else:
        _surface_actor(renderer, _read_surface(path))
    _front_view(renderer)
    scene.flashlight = make_flashlight(renderer)
    scene.targets = [("flashlight", scene.flashlight)]
    if field:
        proximity = vtkProximityField()
        proximity.SetRenderer(renderer)
        proximity.SetDimensions(96, 96, 96)
        proximity.SetPadding(0.2)
        proximity.SetNearValue(6.0)
        proximity.Update()
        output = proximity.GetOutput()
        if output.GetPointData().GetArray("Viscosity") is not None:
            scene.viscosity = output
    return scene


def load_scene(renderer, path=None, field=True):
    """The building (path None) or the file, in renderer."""
    return load_building(renderer, field) if path is None else load_file(renderer, path, field)

"""The library's vtkVolumeProximityField (Debian's VTK 9.1, /usr/bin/python3) on
the wavelet source's default 21³ image at the iso-value 150: the Distance of
every point (exact within the band, the far tier beyond), as "index
hexadecimal-float" lines, for the plugin's test to compare with."""
from physcam import vtkVolumeProximityField
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource

source = vtkRTAnalyticSource()
field = vtkVolumeProximityField()
field.SetInputConnection(source.GetOutputPort())
field.SetIsoValue(150.0)
field.Update()
distance = field.GetOutput().GetPointData().GetArray("Distance")
for n in range(distance.GetNumberOfTuples()):
    print(n, float(distance.GetValue(n)).hex())

<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PhysicalCameraField" class="vtkProximityField" label="Physical Camera Field">
      <Documentation
        long_help="A viscosity field for the physical camera: the distance to the input's surfaces on a regular grid, and a value from it."
        short_help="The physical camera's proximity field of a dataset.">
        The distance from every point of a regular grid around the input to its surfaces
        ("Distance": exact within the exact band, signed as an option), and a value from it
        ("Viscosity" by default): NearValue on the surfaces, falling by e over the falloff
        distance (0: 5% of the diagonal). The output is a vtkImageData that the physical camera
        takes as a viscosity field, or its Distance as a collision field. Computed where the
        data is: on the server in client-server mode.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>The dataset whose surfaces the distance is to.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3"
        default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" max="2048 2048 2048" />
        <Documentation>Grid points along x, y and z (unless VoxelSize is above 0).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The distance between grid points; above 0 it overrides Dimensions.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Padding" command="SetPadding" number_of_elements="1"
        default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>The margin around the input's bounds, a fraction of their diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NearValue" command="SetNearValue" number_of_elements="1"
        default_values="10">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The value on the surfaces.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FalloffDistance" command="SetFalloffDistance"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The distance over which the value falls by e (0: 5% of the diagonal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ExactBand" command="SetExactBand" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The distance from the surfaces within which the distance is exact (at least half a cell diagonal).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Signed" command="SetSigned" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Negative inside a closed surface.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="Viscosity">
        <Documentation>The name of the value array.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
    <SourceProxy name="PhysicalCameraVolumeField" class="vtkVolumeProximityField"
      label="Physical Camera Volume Field">
      <Documentation
        long_help="A viscosity and collision field for the physical camera from a volume's own data: the signed distance to the boundary of what it shows."
        short_help="The physical camera's field of a volume.">
        The signed distance from every point of the volume to the boundary of what is visible
        (the scalars at or above IsoValue, or where the volume's opacity function reaches
        OpacityThreshold; the boundary interpolated within the cells:
        sub-voxel; negative inside), as "Distance", and a value from it ("Viscosity" by default):
        NearValue on and inside the boundary, falling by e over the falloff distance outside. The
        output has the input's grid. Computed where the data is.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>A three-dimensional image with one-component point scalars.</Documentation>
      </InputProperty>
      <IntVectorProperty name="VisibleBy" command="SetVisibleBy" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Iso-value" />
          <Entry value="2" text="Opacity function" />
        </EnumerationDomain>
        <Documentation>What says what is visible: the scalars at or above IsoValue, or where
          OpacityFunction (the volume's scalar opacity, as the color map editor shows it) gives
          at least OpacityThreshold.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="IsoValue" command="SetIsoValue" number_of_elements="1"
        default_values="0">
        <Documentation>The scalars at or above it are visible.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="VisibleBy" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <ProxyProperty name="OpacityFunction" command="SetOpacityFunction">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>The opacity transfer function, for instance the volume's own: in
          pvpython GetOpacityTransferFunction('array name').</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="VisibleBy" value="2" />
        </Hints>
      </ProxyProperty>
      <DoubleVectorProperty name="OpacityThreshold" command="SetOpacityThreshold"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The opacity from which on the volume is visible (0: half the
          function's largest opacity over the data's range).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="VisibleBy" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NearValue" command="SetNearValue" number_of_elements="1"
        default_values="10">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The value on and inside the boundary.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FalloffDistance" command="SetFalloffDistance"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The distance over which the value falls by e (0: 5% of the diagonal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ExactBand" command="SetExactBand" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The distance from the boundary within which the distance is exact (at least half a cell diagonal).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="Viscosity">
        <Documentation>The name of the value array.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

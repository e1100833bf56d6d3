<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- vtkSplitVoxelRepresentation: the "Split Voxel" entry of image data's representations. -->
    <RepresentationProxy name="SplitVoxelRepresentation" class="vtkSplitVoxelRepresentation"
                         processes="client|renderserver|dataserver" si_class="vtkSIProxy">
      <Documentation short_help="Split voxels, drawn by vtkSplitVoxelVolumeMapper.">
        Image data drawn by the split-voxel ray caster: a split-voxel dataset as it is, plain
        image data converted on first use. Colour and opacity come from the lookup table and the
        scalar opacity function of the coloured array.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <DataTypeDomain composite_data_supported="0" name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain attribute_type="any" name="input_array_any" />
      </InputProperty>
      <IntVectorProperty command="SetVisibility" default_values="1" name="Visibility" number_of_elements="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <StringVectorProperty command="SetInputArrayToProcess" element_types="0 0 0 0 2" name="ColorArrayName"
                            no_custom_default="1" number_of_elements="5">
        <RepresentedArrayListDomain name="array_list" input_domain_name="input_array_any">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </RepresentedArrayListDomain>
      </StringVectorProperty>
      <ProxyProperty command="SetColor" name="LookupTable">
        <ProxyGroupDomain name="groups">
          <Group name="transfer_functions" />
        </ProxyGroupDomain>
      </ProxyProperty>
      <ProxyProperty command="SetScalarOpacity" name="ScalarOpacityFunction">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
      </ProxyProperty>
      <DoubleVectorProperty command="SetScalarOpacityUnitDistance" default_values="1"
                            name="ScalarOpacityUnitDistance" number_of_elements="1">
        <BoundsDomain mode="approximate_cell_length" name="bounds">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetShade" default_values="0" name="Shade" number_of_elements="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty command="SetAmbient" default_values="0.0" name="Ambient" number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDiffuse" default_values="1.0" name="Diffuse" number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecular" default_values="0.0" name="Specular" number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecularPower" default_values="100.0" name="SpecularPower"
                            number_of_elements="1">
        <DoubleRangeDomain max="100" min="0" name="range" />
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetPixelTolerance" default_values="1.0" name="PixelTolerance"
                            number_of_elements="1">
        <DoubleRangeDomain min="0.001" max="64" name="range" />
        <Documentation>Refine the octree while a cell projects larger than this many pixels
          (coarser while the view is being interacted with).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetReconstructionMode" default_values="0" name="ReconstructionMode"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Split" value="0" />
          <Entry text="Nearest" value="1" />
          <Entry text="Linear" value="2" />
        </EnumerationDomain>
        <Documentation>Split voxels, or the nearest or trilinear pyramid (a store converted
          with baselines).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetInputKind" default_values="1" name="InputKind" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Labels" value="0" />
          <Entry text="Intensities" value="1" />
        </EnumerationDomain>
        <Documentation>What plain image data holds, for converting it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetMemoryBudget" default_values="0" name="MemoryBudget" number_of_elements="1">
        <IntRangeDomain min="0" name="range" />
        <Documentation>MiB the brick cache may hold (0: a quarter of the machine's memory, at most
          4096).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetMapperBlendMode" default_values="0" name="BlendMode" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Composite" value="0" />
          <Entry text="Maximum Intensity" value="1" />
          <Entry text="Minimum Intensity" value="2" />
          <Entry text="Average Intensity" value="3" />
          <Entry text="Additive" value="4" />
          <Entry text="Isosurface" value="5" />
        </EnumerationDomain>
        <Documentation>How the samples along a ray make its pixel, as vtkVolumeMapper's blend
          modes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetMapperCropping" default_values="0" name="Cropping" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Crop the volume to the regions CroppingRegionFlags keeps, between the
          CroppingRegionPlanes (vtkVolumeMapper's cropping).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetMapperCroppingRegionPlanes" default_values="0 1 0 1 0 1"
                            name="CroppingRegionPlanes" number_of_elements="6">
        <BoundsDomain mode="normal" name="bounds">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>xmin, xmax, ymin, ymax, zmin, zmax, in the data's coordinates.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetMapperCroppingRegionFlags" default_values="8192" name="CroppingRegionFlags"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Sub-volume" value="8192" />
          <Entry text="Fence" value="49020602" />
          <Entry text="Inverted Fence" value="85197125" />
          <Entry text="Cross" value="4289552" />
          <Entry text="Inverted Cross" value="129928175" />
        </EnumerationDomain>
        <Documentation>Which of the 27 regions the planes make are kept.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="SplitVoxelRepresentation" text="Split Voxel" />
      <SubProxy>
        <Proxy name="SplitVoxelRepresentation" proxygroup="representations" proxyname="SplitVoxelRepresentation" />
        <!-- The volume representation's colouring and lighting, kept in step; its Shade and
             unit distance are exposed again below, since its panel group shows for "Volume" only. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
          <Exception name="Shade" />
          <Exception name="ScalarOpacityUnitDistance" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Split Voxel">
            <Property name="PixelTolerance" />
            <Property name="ReconstructionMode" exposed_name="SplitVoxelReconstruction" />
            <Property name="Shade" exposed_name="SplitVoxelShade" />
            <Property name="ScalarOpacityUnitDistance" exposed_name="SplitVoxelScalarOpacityUnitDistance" />
            <Property name="InputKind" exposed_name="SplitVoxelInputKind" />
            <Property name="MemoryBudget" exposed_name="SplitVoxelMemoryBudget" panel_visibility="advanced" />
            <Property name="BlendMode" exposed_name="SplitVoxelBlendMode" />
            <Property name="Cropping" exposed_name="SplitVoxelCropping" />
            <Property name="CroppingRegionPlanes" exposed_name="SplitVoxelCroppingRegionPlanes" />
            <Property name="CroppingRegionFlags" exposed_name="SplitVoxelCroppingRegionFlags" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation"
                                       value="Split Voxel" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>

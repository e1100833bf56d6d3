<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SplitVoxelConverter" class="vtkSplitVoxelConverter" label="Split Voxel Converter">
      <Documentation
        short_help="Convert an image into split voxels."
        long_help="Replaces each block of N x N x N voxels by a split voxel: two values and a plane.">
        Each block of the input image is fitted with one split voxel (Agus et al. 2010): the two
        dominant labels, or the two 2-means clusters of intensities, and the plane between them.
        The output keeps the image geometry; connect a Split Voxel Resampler to see the values.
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
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to convert (one component).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Kind" command="SetKind" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Labels" />
          <Entry value="1" text="Intensity" />
        </EnumerationDomain>
        <Documentation>Labels for a segmentation (values are ids), Intensity for a scan.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlockSize" command="SetBlockSize" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>N: input voxels per split-voxel edge.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Overlap" command="SetOverlap" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="8" />
        <Documentation>M: layers of neighbouring voxels used around each block by the fit.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FitStatistics" command="SetFitStatistics" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Block" />
          <Entry value="0" text="Window (paper)" />
        </EnumerationDomain>
        <Documentation>Which voxels choose each split voxel's values and plane: the block's own (keeps thin
        structures), or the block and its overlap (the paper's).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoarseFit" command="SetCoarseFit" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Direct" />
          <Entry value="0" text="Hierarchy (paper)" />
        </EnumerationDomain>
        <Documentation>Labels: what the levels above the first are fitted to: the input's label statistics under
        each cell (keeps thin structures), or the split voxels of the level below (the paper's). Intensities always
        use the hierarchy.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntensityValue" command="SetIntensityValue" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Mean" />
          <Entry value="0" text="Median (paper)" />
        </EnumerationDomain>
        <Documentation>Intensities: what each cluster of a split voxel, and each uniform voxel, keeps of its voxels:
        their mean (the least squared error) or their median (the paper's).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PlanePlacement" command="SetPlanePlacement" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Volume" />
          <Entry value="0" text="Barycentres (paper)" />
        </EnumerationDomain>
        <Documentation>Where a split voxel's plane crosses its cell: where each side holds its class's share of the
        cell's voxels (thin structures stay thin at coarse levels), or between the classes' barycentres (the
        paper's).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeparationThreshold" command="SetSeparationThreshold" number_of_elements="1"
        default_values="0.25">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Classes whose barycentres are closer than this (in voxels) give a uniform voxel.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IntensityThreshold" command="SetIntensityThreshold" number_of_elements="1"
        default_values="20">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Intensity: clusters whose means differ by less than this give a uniform voxel.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Intensity: the cap on 2-means iterations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BrickSize" command="SetBrickSize" number_of_elements="1" default_values="32"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="256" />
        <Documentation>Cells per brick edge, the unit of storage and of the octree.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Baselines" command="SetBaselines" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also build the nearest and trilinear pyramids, for comparison.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="FileName" label="Store File" command="SetFileName" number_of_elements="1"
        default_values="" panel_visibility="advanced">
        <FileListDomain name="files" />
        <Documentation>Stream the octree into this store (an SQLite file) instead of keeping it in memory.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Worker threads; 0 uses every core.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Split Voxel" />
        <RepresentationType view="RenderView" type="Split Voxel" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="SplitVoxelResampler" class="vtkSplitVoxelResampler" label="Split Voxel Resampler">
      <Documentation
        short_help="Sample split voxels back into an image."
        long_help="Samples a level of a split-voxel volume onto a regular grid with the sharp values.">
        Sampling rate 1 gives back the input grid, with each voxel taking the split voxel's sharp
        value at its centre; higher rates show the planes inside each split voxel.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="SamplingRate" command="SetSamplingRate" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Samples per input voxel along each axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Level" command="SetLevel" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="30" />
        <Documentation>The level L to sample (cells of 2^L voxels); -1 is the finest.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Representation" command="SetRepresentation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split" />
          <Entry value="1" text="Nearest" />
          <Entry value="2" text="Linear" />
        </EnumerationDomain>
        <Documentation>Split voxels, or the nearest or trilinear pyramid (built with Baselines).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Worker threads; 0 uses every core.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Split Voxel" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="SplitVoxelVoxelizer" class="vtkSplitVoxelVoxelizer" label="Split Voxel Voxelizer">
      <Documentation
        short_help="Voxelize surface meshes into a label volume."
        long_help="Each input mesh becomes a label (the first 1, the next 2, ...), through OpenVDB.">
        Closed meshes are classified by their signed distance; meshes with holes are closed by a
        ball of ClosingRadius voxels first. Where meshes overlap, the later input wins. Place the
        meshes with Transform filters upstream. Only the requested extent is labelled, so a Split
        Voxel Converter with a store file streams large scenes.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs" multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>World units per voxel; 0: the bounds' longest side over Resolution.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1" max="16384" />
        <Documentation>Voxels along the longest side of the meshes' bounds (when VoxelSize is 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Empty voxels around the bounds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClosingRadius" command="SetClosingRadius" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>Voxels: holes narrower than twice this are sealed.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Split Voxel" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="SplitVoxelReader" class="vtkSplitVoxelReader" label="Split Voxel Store Reader">
      <Documentation short_help="Read a split-voxel store." long_help="Reads a store written by svx convert.">
        Reads the metadata of a split-voxel store; levels are read when a filter asks for them.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The store to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadIncomplete" command="SetReadIncomplete" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Read a store whose conversion is still running (or was interrupted): the bricks written so far,
          the others empty. Reload Files shows what has arrived since. Off: such a store is an error.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="svx" file_description="Split-voxel store" />
        <RepresentationType view="RenderView" type="Split Voxel" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="SplitVoxelVDBReader" class="vtkSplitVoxelVDBReader" label="OpenVDB Grid Reader">
      <Documentation short_help="Read a grid of an OpenVDB file as image data."
        long_help="Reads one float (or int32) grid of a .vdb file: a fog volume or a level set.">
        The grid named by Grid Name, or the file's first float grid, as image data over the grid's box. Only the
        extent asked for is made dense, so a Split Voxel Converter streams a large grid slab by slab.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The .vdb file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName" number_of_elements="1" default_values="">
        <Documentation>The grid to read; empty: the first float grid.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB grid (Split Voxel)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

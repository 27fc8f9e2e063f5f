<!-- SPDX-FileCopyrightText: 2026 HybridVolume developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HybridVolumeDegreeOfInterest" class="vtkHybridVolumeDOIFilter"
      label="Degree Of Interest">
      <Documentation short_help="Computes a DOI point array in [0,1] from smooth brushes.">
        Computes the degree of interest (DOI) point array that drives the hybrid volume
        renderer: either an existing array passed through (clamped to [0,1]) or smooth
        brushes on any arrays combined by fuzzy OR (max) or AND (min). Brushes are given as
        the "doi" JSON of HybridVolume's scene files, e.g.
        {"combine": "or", "brushes": [{"array": "T", "range": [300, 350], "smooth": 10}]}.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any"/>
      </InputProperty>
      <StringVectorProperty name="PassThroughArray" command="SetInputDOIArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" none_string="None (use brushes)"
          input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>An existing point or cell array in [0,1] to pass through as the DOI
          (clamped). When set, the brushes are ignored.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Brushes" command="SetDOIFromJSON" number_of_elements="1"
        default_values="" panel_visibility="default">
        <Documentation>Smooth brushes as the "doi" JSON of the scene files, e.g.
          {"combine": "or", "brushes": [{"array": "T", "range": [300, 350], "smooth": 10}]}.
          Empty: DOI = 1 everywhere.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName"
        number_of_elements="1" default_values="DOI" panel_visibility="advanced">
        <Documentation>Name of the output point array.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="HybridVolume"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="HybridVolumeBrickPartition" class="vtkHybridVolumeBrickPartition"
      label="Brick Partition">
      <Documentation short_help="Splits an unstructured grid into kD-tree bricks for hybrid raycasting.">
        Splits a linear unstructured grid into kD-tree bricks (median of cell centroids on the
        longest axis) of at most MaxCellsPerBrick cells and MaxPointsPerBrick points. Cells are
        never tetrahedralized: a cell straddling a split belongs to every brick it touches, with
        the polygons where it meets the brick faces in the brick's field data. Output: one
        partition per brick with all arrays and vtkOriginalCellIds / vtkOriginalPointIds; the
        kD-tree is in the output's field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
      </InputProperty>
      <IdTypeVectorProperty name="MaxCellsPerBrick" command="SetMaxCellsPerBrick"
        number_of_elements="1" default_values="65536">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Most cells per brick (straddling cells count in every brick).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="MaxPointsPerBrick" command="SetMaxPointsPerBrick"
        number_of_elements="1" default_values="65536">
        <IntRangeDomain name="range" min="8"/>
        <Documentation>Most distinct points per brick.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="ComputeCaps" command="SetComputeCaps" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Compute the polygons where straddling cells meet the brick faces.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="HybridVolume"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <RepresentationProxy name="HybridVolumeRepresentation" class="vtkHybridVolumeRepresentation"
      processes="client|dataserver|renderserver" si_class="vtkSIProxy">
      <Documentation>
        Hybrid brick raycasting of unstructured grids of mixed cells (Muigg et al. 2007):
        cells are never tetrahedralized; colours come from the colour map, the optical model
        from the properties below.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array_any" attribute_type="any"/>
        <InputArrayDomain name="input_array_point" attribute_type="point" number_of_components="1"/>
      </InputProperty>
      <IntVectorProperty name="Visibility" command="SetVisibility" default_values="1"
        number_of_elements="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <StringVectorProperty name="ColorArrayName" command="SetInputArrayToProcess"
        element_types="0 0 0 0 2" no_custom_default="1" number_of_elements="5">
        <RepresentedArrayListDomain name="array_list" input_domain_name="input_array_any">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </RepresentedArrayListDomain>
      </StringVectorProperty>
      <ProxyProperty name="LookupTable" command="SetColor">
        <ProxyGroupDomain name="groups">
          <Group name="transfer_functions"/>
        </ProxyGroupDomain>
      </ProxyProperty>
      <ProxyProperty name="ScalarOpacityFunction" command="SetScalarOpacity">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions"/>
        </ProxyGroupDomain>
        <Documentation>The opacity editor's function of the coloured array. Without a
          Degree Of Interest Array it is the degree of interest d = PWF(s), evaluated at
          every sample: opacity f_alpha * d, colour d * LUT(s) + (1 - d) * context
          luminance.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="OpacityUnitDistance" command="SetOpacityUnitDistance"
        default_values="0" number_of_elements="1" label="Opacity Unit Distance">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The length over which the focus opacity accumulates (as the volume
          representation's Scalar Opacity Unit Distance). 0: automatic, the distance that
          gives a typical ray through the mesh an optical depth of about 1 (the mean chord
          of its bounding box times the mean extinction of its values), computed when the
          data or the coloured array change; edits of the opacity function then act on
          it as d = PWF(s) says.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MapScalars" command="SetMapScalars" default_values="1"
        number_of_elements="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <StringVectorProperty name="DOIArray" command="SetDOIArrayName" number_of_elements="1"
        default_values="None (opacity editor)" no_custom_default="1"
        label="Degree Of Interest Array">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
          none_string="None (opacity editor)" input_domain_name="input_array_point">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Which degree of interest (DOI) rules. An array: this point array in
          [0,1] (clamped; e.g. from the Degree Of Interest filter) is the DOI, and the
          opacity editor's function is not used. None: the opacity editor's function of
          the coloured array is the DOI, d = PWF(s) at every sample.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FocusOpacity" command="SetFocusOpacity" default_values="0.8"
        number_of_elements="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>f_alpha: the opacity (per unit distance) where the DOI is 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContextOpacity" command="SetContextOpacity"
        default_values="0.3" number_of_elements="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Opacity of the boundary (context) samples.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContextLuminance" command="SetContextLuminance"
        default_values="0" number_of_elements="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryMode" command="SetBoundaryMode" default_values="1"
        number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Silhouette"/>
          <Entry value="2" text="Shaded Surface"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundaryColor" command="SetBoundaryColor"
        default_values="1 1 1" number_of_elements="3" panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="OpticalModel" command="SetOpticalModel" default_values="0"
        number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Emission-Absorption"/>
          <Entry value="1" text="Smooth Iso-Surfaces"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="InterpolationScheme" command="SetInterpolationScheme"
        default_values="0" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean Value Coordinates"/>
          <Entry value="1" text="Isoparametric"/>
          <Entry value="2" text="Linear"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="Quality" command="SetQualityPreset" default_values="1"
        number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Interactive"/>
          <Entry value="1" text="Still"/>
          <Entry value="2" text="Presentation"/>
          <Entry value="3" text="Reference"/>
        </EnumerationDomain>
        <Documentation>Quality of still renders; interaction always uses the interactive
          preset.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InteractiveSinglePeel" command="SetInteractiveSinglePeel"
        default_values="0" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>During interaction, one depth peel per brick (the paper's mode):
          faster, but what lies behind a brick's first mesh exit is missing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InteractiveSubsampling" command="SetInteractiveSubsampling"
        default_values="2" number_of_elements="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>During interaction, one ray per N x N pixels (2: half resolution),
          magnified to the view with the boundary's silhouettes and first and last
          samples kept sharp; 1: full resolution.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InteractiveUnstructuredShare"
        command="SetInteractiveUnstructuredShare" default_values="0.25" number_of_elements="1"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>During interaction, more bricks are drawn resampled (structured): only
          the most interesting bricks within this share of the texture budget's room are
          raycast cell by cell (1: as in still renders; 0: none). Each brick is resampled
          once.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LinearCellTolerance" command="SetLinearCellTolerance"
        default_values="0.0009765625" number_of_elements="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>No mean value (or isoparametric) samples in cells whose point values
          are linear within this fraction of the scalar range (they would reproduce the
          linear samples there); 0: in every non-tetrahedral cell.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxCellsPerBrick" command="SetMaxCellsPerBrick" default_values="65536"
        number_of_elements="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="65536"/>
        <Documentation>Split the grid into kD bricks of at most this many cells (0: one
          brick, always cell by cell). Bricks are needed for the texture budget's structured
          bricks.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TextureBudget" command="SetTextureBudgetMiB"
        default_values="-1" number_of_elements="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1" max="16384"/>
        <Documentation>Texture memory (MiB) for all bricks. Every brick holds at least its
          resampled 3D texture; the most interesting bricks are raycast cell by cell while
          their cell data fits. 0: every brick resampled (structured). -1 (default):
          automatic, a quarter of the GPU memory the driver reports (NVIDIA, AMD; for
          Mesa's llvmpipe the host's memory, where its textures live), else 128 MiB. In
          parallel the budget applies per rank.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StructuredErrorTolerance" command="SetStructuredErrorTolerance"
        default_values="0.05" number_of_elements="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Still renders raycast a brick cell by cell only where its resampled
          texture would show: bricks whose texture differs from the field at their points by
          at most this (root mean square of the colour and opacity differences where either
          is visible) stay resampled however much budget is left. 0: every brick the budget
          fits is raycast cell by cell.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Distribution" command="SetDistributionMode" default_values="0"
        number_of_elements="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Redistribute"/>
          <Entry value="1" text="Pre-partitioned (bounds)"/>
        </EnumerationDomain>
        <Documentation>In parallel (pvbatch, pvserver): Redistribute lets ParaView split
          the mesh into one box per rank (kD cuts over the points), each rank holding
          every cell that reaches into its box whole, and composite the ranks' images
          in visibility order; the image is the serial one. Pre-partitioned moves no
          data and orders the ranks by their pieces' bounds: only for pieces whose
          bounding boxes do not overlap.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="HybridVolumeRepresentation" text="Hybrid Volume"/>
      <SubProxy>
        <Proxy name="HybridVolumeRepresentation" proxygroup="representations"
          proxyname="HybridVolumeRepresentation"/>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Hybrid Volume">
            <Property name="DOIArray"/>
            <Property name="FocusOpacity"/>
            <Property name="OpacityUnitDistance"/>
            <Property name="ContextOpacity"/>
            <Property name="ContextLuminance"/>
            <Property name="BoundaryMode"/>
            <Property name="BoundaryColor"/>
            <Property name="OpticalModel"/>
            <Property name="InterpolationScheme"/>
            <Property name="Quality"/>
            <Property name="InteractiveSinglePeel"/>
            <Property name="InteractiveSubsampling"/>
            <Property name="InteractiveUnstructuredShare"/>
            <Property name="LinearCellTolerance"/>
            <Property name="MaxCellsPerBrick"/>
            <Property name="TextureBudget"/>
            <Property name="StructuredErrorTolerance"/>
            <Property name="Distribution"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Hybrid Volume"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>

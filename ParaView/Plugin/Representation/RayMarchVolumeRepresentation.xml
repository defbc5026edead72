<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's image volume representation (UniformGridVolumeRepresentation) drawn by
         vtkRayMarchVolumeMapper, with the mapper's settings as properties. -->
    <RepresentationProxy name="RayMarchVolumeRepresentation"
                         class="vtkRayMarchVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIProxy"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>Volume rendering of image data with vtkRayMarchVolumeMapper.</Documentation>
      <DoubleVectorProperty name="RayMarchSampleDistance"
                            command="SetSampleDistance"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12" />
        <Documentation>Distance between two samples along a ray, in the data's units (used
        when RayMarchAutoAdjustSampleDistances is off).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RayMarchAutoAdjustSampleDistances"
                         command="SetAutoAdjustSampleDistances"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>The step follows the data's spacing (as VTK's
        AutoAdjustSampleDistances).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchJittering"
                         command="SetUseJittering"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Jitter each ray's first sample by a fraction of a step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchJitterNoise"
                         command="SetJitterNoise"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Blue noise" />
          <Entry value="1" text="White noise" />
          <Entry value="3" text="VTK noise" />
        </EnumerationDomain>
        <Documentation>The noise that jitters the first samples.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchPreIntegration"
                         command="SetPreIntegration"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Pre-integrated classification of each segment between two
        samples.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchEmptySpaceSkipping"
                         command="SetEmptySpaceSkipping"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Leap over blocks that the transfer function leaves
        transparent.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchInteriorEmptySpaceSkipping"
                         command="SetInteriorEmptySpaceSkipping"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>With empty-space skipping, leap over the empty blocks inside each ray
        too, not only at its two ends.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchAutomaticEmptySpaceSkipping"
                         command="SetAutomaticEmptySpaceSkipping"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>With empty-space skipping, draw without it on unshaded frames whose
        empty blocks hold under one sample a block crossed (the leaps would cost more than
        they save).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchTableLookup"
                         command="SetTableLookup"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Filtered" />
          <Entry value="2" text="Refined" />
        </EnumerationDomain>
        <Documentation>How the transfer-function tables are read: filtered by the texture
        unit (as VTK), or one nearest read of a table refined 16 times (cheaper on a software
        rasterizer); automatic: refined in software, filtered on a GPU.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchMaximumBrickSize"
                         command="SetMaximumBrickSize"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>0: each rank's piece in one 3D texture while it fits, else in the
        largest bricks that do; n: bricks of at most n points a side.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="RayMarchGPUMemoryBudget"
                            command="SetGPUMemoryBudget"
                            number_of_elements="1"
                            default_values="0">
        <Documentation>Bytes the bricks' textures may take together (0: no budget); bricks
        past it are streamed, with a warning.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="RayMarchNumberOfBricks"
                         command="GetNumberOfBricks"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The bricks the last frame drew the (root rank's) piece in.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchProgressiveRefinement"
                         command="SetProgressiveRefinement"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Still frames accumulate jittered frames towards the
        integral.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchProgressiveFrames"
                         command="SetProgressiveFrames"
                         number_of_elements="1"
                         default_values="16">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Frames that progressive refinement accumulates.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchProgressiveHalvings"
                         command="SetProgressiveHalvings"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="8" />
        <Documentation>Times the step halves, a new mean each time, after each level's
        frames: the mean of jittered frames keeps its step's bias, a finer step goes below
        it.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <!-- "Ray March Volume" beside "Volume" for image data. -->
    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="RayMarchVolumeRepresentation" text="Ray March Volume" />
      <SubProxy>
        <Proxy name="RayMarchVolumeRepresentation"
               proxygroup="representations"
               proxyname="RayMarchVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Ray March Volume">
            <Property name="RayMarchSampleDistance" />
            <Property name="RayMarchAutoAdjustSampleDistances" />
            <Property name="RayMarchJittering" />
            <Property name="RayMarchJitterNoise" />
            <Property name="RayMarchPreIntegration" />
            <Property name="RayMarchEmptySpaceSkipping" />
            <Property name="RayMarchInteriorEmptySpaceSkipping" />
            <Property name="RayMarchAutomaticEmptySpaceSkipping" />
            <Property name="RayMarchTableLookup" />
            <Property name="RayMarchMaximumBrickSize" />
            <Property name="RayMarchGPUMemoryBudget" />
            <Property name="RayMarchNumberOfBricks" />
            <Property name="RayMarchProgressiveRefinement" />
            <Property name="RayMarchProgressiveFrames" />
            <Property name="RayMarchProgressiveHalvings" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Ray March Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>

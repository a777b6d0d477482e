<ServerManagerConfiguration>
  <!--
    The illustration stages as ParaView proxies. A drawing is the chain
      mesh -> Scene Surface -> Feature Lines -> Line Paths -> Line Visibility
           -> Illustrative Effects (optional) -> Line Styles -> Line Drawing Writer
    where Line Visibility's Occluders and Illustrative Effects' Surface are the Scene
    Surface. Every stage that depends on the view has a View (image size, DPI, camera);
    give all of them the same one (illustration.py: ShareView, or `b.View = a.View`), so
    one camera move re-executes exactly the stages that depend on it.
    Every numeric parameter is animateable: ParaView's animation view keyframes each one.
  -->

  <!-- ================================================================ cameras, lights -->
  <ProxyGroup name="illustration_cameras">
    <Proxy name="Camera" class="vtkCamera" label="Camera">
      <Documentation>A camera of a drawing's view or of a camera effect.</Documentation>
      <DoubleVectorProperty name="Position" command="SetPosition" number_of_elements="3"
                            default_values="0 0 1" animateable="1" />
      <DoubleVectorProperty name="FocalPoint" command="SetFocalPoint" number_of_elements="3"
                            default_values="0 0 0" animateable="1" />
      <DoubleVectorProperty name="ViewUp" command="SetViewUp" number_of_elements="3"
                            default_values="0 1 0" animateable="1" />
      <DoubleVectorProperty name="ViewAngle" command="SetViewAngle" number_of_elements="1"
                            default_values="30" animateable="1">
        <DoubleRangeDomain name="range" min="0.01" max="179" />
      </DoubleVectorProperty>
      <IntVectorProperty name="ParallelProjection" command="SetParallelProjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="ParallelScale" command="SetParallelScale"
                            number_of_elements="1" default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="1e-12" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ClippingRange" command="SetClippingRange"
                            number_of_elements="2" default_values="0.01 1000.01" animateable="1" />
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="illustration_lights">
    <Proxy name="Light" class="vtkLight" label="Light">
      <Documentation>The light of a lit-volume effect.</Documentation>
      <DoubleVectorProperty name="Position" command="SetPosition" number_of_elements="3"
                            default_values="0 0 1" animateable="1" />
      <DoubleVectorProperty name="FocalPoint" command="SetFocalPoint" number_of_elements="3"
                            default_values="0 0 0" animateable="1" />
      <IntVectorProperty name="Positional" command="SetPositional" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="ConeAngle" command="SetConeAngle" number_of_elements="1"
                            default_values="30" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="180" />
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>

  <!-- ============================================================================ view -->
  <ProxyGroup name="illustration_views">
    <Proxy name="View" class="vtkIllustrationView" label="Drawing View">
      <Documentation>The view of a drawing: image size, resolution and camera.</Documentation>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="2"
                         default_values="1024 1024" animateable="1">
        <IntRangeDomain name="range" min="1 1" max="32768 32768" />
      </IntVectorProperty>
      <DoubleVectorProperty name="DPI" command="SetDPI" number_of_elements="1"
                            default_values="96" animateable="1">
        <DoubleRangeDomain name="range" min="1" max="10000" />
      </DoubleVectorProperty>
      <ProxyProperty name="Camera" command="SetCamera">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_cameras" name="Camera" />
        </ProxyListDomain>
      </ProxyProperty>
    </Proxy>
  </ProxyGroup>

  <!-- ========================================================================= effects -->
  <ProxyGroup name="illustration_internal">
    <!-- What every effect has: f_P, weight, the attribute it drives, a name. -->
    <Proxy name="EffectBase" class="vtkIllustrativeEffect">
      <StringVectorProperty name="EffectName" command="SetName" number_of_elements="1"
                            default_values="" panel_visibility="advanced" />
      <DoubleVectorProperty name="Weight" command="SetWeight" number_of_elements="1"
                            default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Factor on the influence (may exceed 1 from scripts).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Attribute" command="SetAttribute" number_of_elements="1"
                            default_values="Width">
        <StringListDomain name="list">
          <String value="Width" />
          <String value="Saturation" />
          <String value="Opacity" />
          <String value="Color" />
          <String value="Randomness" />
          <String value="StyleMorph" />
        </StringListDomain>
        <Documentation>The line attribute the effect drives.</Documentation>
      </StringVectorProperty>
      <ProxyProperty name="TransferFunction" command="SetTransferFunction"
                     label="Transfer Function">
        <ProxyListDomain name="proxy_list">
          <Proxy group="piecewise_functions" name="PiecewiseFunction" />
        </ProxyListDomain>
        <Documentation>f_P: t in [0,1] to the influence (Points: t, f, 0.5, 0 each).</Documentation>
      </ProxyProperty>
      <StringVectorProperty name="Scope" command="AddScopeObject"
                            clean_command="RemoveAllScopeObjects" repeat_command="1"
                            number_of_elements_per_command="1" number_of_elements="0"
                            default_values="">
        <Documentation>
          The objects the effect applies to, by name (a block's name, or a node of the
          object hierarchy); empty: every object. A group's scope narrows its children's;
          a name the scene does not have is an error.
        </Documentation>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="illustration_effects">
    <Proxy name="SphereEffect" class="vtkSphereEffect" label="Sphere Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>A spherical volume of interest: t from the centre to the radius.</Documentation>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
                            default_values="0 0 0" animateable="1" />
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
                            default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="1e-12" />
      </DoubleVectorProperty>
      <PropertyGroup label="Sphere" panel_widget="InteractiveSphere">
        <Property function="Center" name="Center" />
        <Property function="Radius" name="Radius" />
      </PropertyGroup>
    </Proxy>

    <Proxy name="BoxEffect" class="vtkBoxEffect" label="Box Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>An axis-aligned box volume of interest.</Documentation>
      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="6"
                            default_values="-0.5 0.5 -0.5 0.5 -0.5 0.5" animateable="1" />
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ray" />
          <Entry value="1" text="Surface Distance" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="DistanceScale" command="SetDistanceScale"
                            number_of_elements="1" default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="1e-12" />
      </DoubleVectorProperty>
    </Proxy>

    <Proxy name="PlaneSweepEffect" class="vtkPlaneSweepEffect" label="Plane Sweep Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>A plane sweeping along a ray: t is the position along it.</Documentation>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3"
                            default_values="0 0 0" animateable="1" />
      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="3"
                            default_values="0 0 1" animateable="1" />
      <!-- Segment before UseManualSegment: ParaView pushes properties in this order, and
           SetSegment turns the manual segment on; UseManualSegment then says whether. -->
      <DoubleVectorProperty name="Segment" command="SetSegment" number_of_elements="2"
                            default_values="0 1" animateable="1" />
      <IntVectorProperty name="UseManualSegment" command="SetUseManualSegment"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Off: the segment is the scene's extent along the ray.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Sweep Plane" panel_widget="InteractivePlane">
        <Property function="Origin" name="Origin" />
        <Property function="Normal" name="Direction" />
      </PropertyGroup>
    </Proxy>

    <Proxy name="ImplicitFunctionEffect" class="vtkImplicitFunctionEffect"
           label="Implicit Function Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>Any implicit function (plane, box, sphere, cylinder) as a volume of interest.</Documentation>
      <ProxyProperty name="Function" command="SetFunction">
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Sphere" />
          <Proxy group="implicit_functions" name="Plane" />
          <Proxy group="implicit_functions" name="Box" />
          <Proxy group="implicit_functions" name="Cylinder" />
        </ProxyListDomain>
      </ProxyProperty>
      <DoubleVectorProperty name="Offset" command="SetOffset" number_of_elements="1"
                            default_values="0" animateable="1" />
      <DoubleVectorProperty name="DistanceScale" command="SetDistanceScale"
                            number_of_elements="1" default_values="1" animateable="1" />
    </Proxy>

    <Proxy name="CameraEffect" class="vtkCameraEffect" label="Camera Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>An effect camera's view frustum.</Documentation>
      <ProxyProperty name="EffectCamera" command="SetEffectCamera">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_cameras" name="Camera" />
        </ProxyListDomain>
      </ProxyProperty>
      <DoubleVectorProperty name="Aspect" command="SetAspect" number_of_elements="1"
                            default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutsideValue" command="SetOutsideValue"
                            number_of_elements="1" default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="UseClippingRange" command="SetUseClippingRange"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </Proxy>

    <Proxy name="LitVolumeEffect" class="vtkLitVolumeEffect" label="Lit Volume Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>A light's lit volume.</Documentation>
      <ProxyProperty name="Light" command="SetLight">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_lights" name="Light" />
        </ProxyListDomain>
      </ProxyProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lambert" />
          <Entry value="1" text="Angle" />
        </EnumerationDomain>
      </IntVectorProperty>
    </Proxy>

    <Proxy name="DepthCueEffect" class="vtkDepthCueEffect" label="Depth Cue Effect"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>Distance from the drawing's camera.</Documentation>
      <!-- Range before UseManualRange (see Segment above). -->
      <DoubleVectorProperty name="Range" command="SetRange" number_of_elements="2"
                            default_values="0 1" animateable="1" />
      <IntVectorProperty name="UseManualRange" command="SetUseManualRange"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Off: the range is the scene's depth range from the camera.</Documentation>
      </IntVectorProperty>
    </Proxy>

    <Proxy name="EffectGroup" class="vtkIllustrativeEffectGroup" label="Effect Group"
           base_proxygroup="illustration_internal" base_proxyname="EffectBase">
      <Documentation>Children effects combined by a blend function.</Documentation>
      <IntVectorProperty name="BlendFunction" command="SetBlendFunction"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Max" />
          <Entry value="1" text="Min" />
          <Entry value="2" text="Sum" />
          <Entry value="3" text="Multiply" />
          <Entry value="4" text="Average" />
          <Entry value="5" text="Weighted Average" />
          <Entry value="6" text="Replace" />
        </EnumerationDomain>
      </IntVectorProperty>
      <ProxyProperty name="Effects" command="AddEffect" clean_command="RemoveAllEffects"
                     repeatable="1">
        <ProxyGroupDomain name="groups">
          <Group name="illustration_effects" />
        </ProxyGroupDomain>
        <Documentation>The children (illustration.py: Effect() makes one).</Documentation>
      </ProxyProperty>
    </Proxy>
  </ProxyGroup>

  <!-- ========================================================================== styles -->
  <ProxyGroup name="illustration_styles">
    <Proxy name="LineStyle" class="vtkLineStyle" label="Line Style">
      <Documentation>A daLi! line style: a parametric deviation from the path.</Documentation>
      <DoubleVectorProperty name="ControlVertices" command="AddControlVertex"
                            clean_command="RemoveAllControlVertices" repeat_command="1"
                            number_of_elements_per_command="2" number_of_elements="0"
                            default_values="">
        <Documentation>(s, v) pairs: the deviation v at the arc-length fraction s.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Interpolation" command="SetInterpolation" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Polyline" />
          <Entry value="1" text="B-Spline" />
          <Entry value="2" text="Chordal Spline" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="Mapping" command="SetMapping" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Stretch" />
          <Entry value="1" text="Repeat" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="Period" command="SetPeriod" number_of_elements="1"
                            default_values="60" animateable="1">
        <DoubleRangeDomain name="range" min="0.001" max="1e6" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Amplitude" command="SetAmplitude" number_of_elements="1"
                            default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="-1e4" max="1e4" />
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfStrokes" command="SetNumberOfStrokes"
                         number_of_elements="1" default_values="1" animateable="1">
        <IntRangeDomain name="range" min="1" max="16" />
      </IntVectorProperty>
      <DoubleVectorProperty name="StrokeSpacing" command="SetStrokeSpacing"
                            number_of_elements="1" default_values="1.5" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1000" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StrokePhase" command="SetStrokePhase" number_of_elements="1"
                            default_values="0.37" animateable="1">
        <DoubleRangeDomain name="range" min="-1000" max="1000" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ToolAngle" command="SetToolAngle" number_of_elements="1"
                            default_values="45" animateable="1" />
      <DoubleVectorProperty name="Calligraphy" command="SetCalligraphy" number_of_elements="1"
                            default_values="0" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="LineEnd" command="SetLineEnd" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Butt" />
          <Entry value="1" text="Round" />
          <Entry value="2" text="Tapered" />
          <Entry value="3" text="Overshoot" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="TaperLength" command="SetTaperLength" number_of_elements="1"
                            default_values="12" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Overshoot" command="SetOvershoot" number_of_elements="1"
                            default_values="4" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Dash" command="SetDash" number_of_elements="2"
                            default_values="0 0" animateable="1" />
      <DoubleVectorProperty name="Width" command="SetWidth" number_of_elements="1"
                            default_values="1.5" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1000" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Color" command="SetColor" number_of_elements="3"
                            default_values="0 0 0" animateable="1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Width" value="-1" inverse="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Randomness" command="SetRandomness" number_of_elements="1"
                            default_values="0" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Irregularity" command="SetIrregularity"
                            number_of_elements="1" default_values="0" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1e4" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Pressure" command="SetPressure" number_of_elements="1"
                            default_values="0" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndVariation" command="SetEndVariation"
                            number_of_elements="1" default_values="0" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1e4" />
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>

  <!-- ========================================================================= filters -->
  <ProxyGroup name="filters">
    <SourceProxy name="IllustrationSceneSurface" class="vtkSceneSurfaceFilter"
                 label="Illustration Scene Surface">
      <Documentation short_help="Weld, triangulate and analyse meshes for line drawing.">
        The camera-free scene stage: each input (a polygonal mesh or a multiblock of them)
        is an object; points are welded, polygons triangulated, normals and per-object
        topology found. Re-executes only when the meshes change.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkMultiBlockDataSet" />
          <DataType value="vtkPartitionedDataSetCollection" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
                            number_of_elements="1" default_values="">
        <Documentation>Cell array of part labels: borders are drawn between parts.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Illustration" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="IllustrationFeatureLines" class="vtkFeatureLineExtractor"
                 label="Illustration Feature Lines">
      <Documentation short_help="Contours, creases, boundaries, borders of a scene surface.">
        The feature lines of the Scene Surface as seen from the View.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <ProxyProperty name="View" command="SetView">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_views" name="View" />
        </ProxyListDomain>
      </ProxyProperty>
      <IntVectorProperty name="ExtractContours" command="SetExtractContours"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="ExtractSmoothContours" command="SetExtractSmoothContours"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="ExtractBoundaries" command="SetExtractBoundaries"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="ExtractNonManifold" command="SetExtractNonManifold"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="ExtractBorders" command="SetExtractBorders"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="ExtractCreases" command="SetExtractCreases"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="CreaseAngle" command="SetCreaseAngle" number_of_elements="1"
                            default_values="60" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="180" />
      </DoubleVectorProperty>
      <IntVectorProperty name="ExtractSuggestiveContours" command="SetExtractSuggestiveContours"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="SuggestiveContourDerivative"
                            command="SetSuggestiveContourDerivative" number_of_elements="1"
                            default_values="300" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SuggestiveContourAngle" command="SetSuggestiveContourAngle"
                            number_of_elements="1" default_values="30" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="89" />
      </DoubleVectorProperty>
      <IntVectorProperty name="ExtractIntersections" command="SetExtractIntersections"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Illustration" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="IllustrationLinePaths" class="vtkFeatureLineChainer"
                 label="Illustration Line Paths">
      <Documentation short_help="Chain feature-line segments into paths.">
        Chains the two-point feature lines into paths with a PathParameter, the
        parameterization that styles follow from frame to frame.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="MergeEdgeTypes" command="SetMergeEdgeTypes"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="FollowPreviousContours" command="SetFollowPreviousContours"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Illustration" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="IllustrationLineVisibility" class="vtkLineVisibilityFilter"
                 label="Illustration Line Visibility">
      <Documentation short_help="Exact hidden-line removal (Embree).">
        Splits each path where its visibility changes against the Occluders (the Scene
        Surface) and labels the pieces Visible (and QuantitativeInvisibility).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <InputProperty name="Occluders" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <ProxyProperty name="View" command="SetView">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_views" name="View" />
        </ProxyListDomain>
      </ProxyProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.05" max="1000" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="1e-6" max="10" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumPieceLength" command="SetMinimumPieceLength"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100" />
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeQuantitativeInvisibility"
                         command="SetComputeQuantitativeInvisibility" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="CullOccluders" command="SetCullOccluders" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Build the occluders' BVHs from only the faces that can hide these lines in this
          view (the same drawing, faster for one view of a large mesh). The first camera
          move after it builds the whole BVHs once. Off: one BVH for every view.
        </Documentation>
      </IntVectorProperty>
      <!-- Statistics of the last execution (rank 0's under MPI). -->
      <IdTypeVectorProperty name="NumberOfRays" command="GetNumberOfRays"
                            information_only="1" number_of_elements="1" default_values="0" />
      <IntVectorProperty name="NumberOfRounds" command="GetNumberOfRounds"
                         information_only="1" number_of_elements="1" default_values="0" />
      <DoubleVectorProperty name="TraceSeconds" command="GetTraceSeconds"
                            information_only="1" number_of_elements="1" default_values="0" />
      <Hints>
        <ShowInMenu category="Illustration" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="IllustrativeEffects" class="vtkIllustrativeEffectFilter"
                 label="Illustrative Effects">
      <Documentation short_help="Spatial effects drive line attributes.">
        Evaluates the Effect (one effect or a group) at every line point and writes the
        attributes it drives (Width, Saturation, ...) as point arrays between each
        attribute's base and maximum.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <ProxyProperty name="Effect" command="SetEffect">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_effects" name="SphereEffect" />
          <Proxy group="illustration_effects" name="PlaneSweepEffect" />
          <Proxy group="illustration_effects" name="BoxEffect" />
          <Proxy group="illustration_effects" name="ImplicitFunctionEffect" />
          <Proxy group="illustration_effects" name="CameraEffect" />
          <Proxy group="illustration_effects" name="LitVolumeEffect" />
          <Proxy group="illustration_effects" name="DepthCueEffect" />
          <Proxy group="illustration_effects" name="EffectGroup" />
        </ProxyListDomain>
      </ProxyProperty>
      <ProxyProperty name="View" command="SetView">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_views" name="View" />
        </ProxyListDomain>
      </ProxyProperty>
      <StringVectorProperty name="AttributeRanges" command="SetAttributeRange"
                            clean_command="RemoveAllAttributeRanges" repeat_command="1"
                            number_of_elements_per_command="3" element_types="2 1 1"
                            number_of_elements="0" default_values="">
        <Documentation>(name, base, maximum) triples, e.g. Width 0.5 4.</Documentation>
      </StringVectorProperty>
      <ProxyProperty name="ColorTransferFunction" command="SetColorTransferFunction">
        <Documentation>
          The colours of the Color attribute: the influence of the effects that drive
          Color, 0 to 1, through this colour map (a ParaView colour map, e.g.
          GetColorTransferFunction('IllustrationColor'), its range 0 to 1).
        </Documentation>
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables" />
        </ProxyGroupDomain>
      </ProxyProperty>
      <Hints>
        <ShowInMenu category="Illustration" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="IllustrationLineStyles" class="vtkLineStyleFilter"
                 label="Illustration Line Styles">
      <Documentation short_help="Strokes in image space from styled paths.">
        Turns the visible (and hidden) pieces into strokes in image coordinates: the
        paths' styles, widths and colours, hidden lines omitted, dashed or faint.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <ProxyProperty name="View" command="SetView">
        <ProxyListDomain name="proxy_list">
          <Proxy group="illustration_views" name="View" />
        </ProxyListDomain>
      </ProxyProperty>
      <ProxyProperty name="DefaultStyle" command="SetDefaultStyle">
        <ProxyGroupDomain name="groups">
          <Group name="illustration_styles" />
        </ProxyGroupDomain>
        <Documentation>The style of every object (none: plain lines; illustration.py: Style()).</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="Frame" command="SetFrame" number_of_elements="1"
                         default_values="0" animateable="1" />
      <DoubleVectorProperty name="LineWidth" command="SetLineWidth" number_of_elements="1"
                            default_values="1.5" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="1000" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LineColor" command="SetLineColor" number_of_elements="3"
                            default_values="0 0 0" animateable="1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="HiddenLineMode" command="SetHiddenLineMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Omit" />
          <Entry value="1" text="Dashed" />
          <Entry value="2" text="Faint" />
          <Entry value="3" text="Dashed Faint" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="HiddenWidthFactor" command="SetHiddenWidthFactor"
                            number_of_elements="1" default_values="1" animateable="1">
        <DoubleRangeDomain name="range" min="0" max="10" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing"
                            number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumPathLength" command="SetMinimumPathLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
      </DoubleVectorProperty>
      <StringVectorProperty name="ObjectWidths" command="SetObjectWidth"
                            clean_command="RemoveAllObjectWidths" repeat_command="1"
                            number_of_elements_per_command="2" element_types="2 1"
                            number_of_elements="0" default_values="">
        <Documentation>(object, factor) pairs: that object's lines (and its children's in
          the object hierarchy) this many times as wide.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ObjectSaturations" command="SetObjectSaturation"
                            clean_command="RemoveAllObjectSaturations" repeat_command="1"
                            number_of_elements_per_command="2" element_types="2 1"
                            number_of_elements="0" default_values="">
        <Documentation>(object, factor) pairs: that object's saturation times this.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ObjectColors" command="SetObjectColor"
                            clean_command="RemoveAllObjectColors" repeat_command="1"
                            number_of_elements_per_command="4" element_types="2 1 1 1"
                            number_of_elements="0" default_values="">
        <Documentation>(object, r, g, b) quadruples, each in [0, 1]: that object's line
          colour in place of the style's or LineColor (a Color effect still wins).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ObjectHiddenLineModes" command="SetObjectHiddenLineMode"
                            clean_command="RemoveAllObjectHiddenLineModes" repeat_command="1"
                            number_of_elements_per_command="2" element_types="2 0"
                            number_of_elements="0" default_values="">
        <Documentation>(object, mode) pairs: how that object's hidden lines are drawn in
          place of HiddenLineMode: 0 omitted, 1 dashed, 2 faint, 3 dashed and faint.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Illustration" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- ========================================================================= writers -->
  <ProxyGroup name="writers">
    <WriterProxy name="LineDrawingWriter" class="vtkLineDrawingWriter"
                 file_name_method="SetFileName" label="Line Drawing" supports_parallel="1">
      <Documentation short_help="Write strokes as SVG, PDF, EPS, PNG or TIFF.">
        Draws the strokes of Illustration Line Styles on a page of the View's size; the
        format follows the file's extension. Written under a temporary name and renamed
        when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files" />
      </StringVectorProperty>
      <ProxyProperty name="View" command="SetView">
        <ProxyGroupDomain name="groups">
          <Group name="illustration_views" />
        </ProxyGroupDomain>
        <Documentation>None (the default): the page the strokes were made for.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="BackgroundColor" command="SetBackgroundColor"
                            number_of_elements="3" default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="TransparentBackground" command="SetTransparentBackground"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="Labels" command="SetLabels" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <StringVectorProperty name="LabelObjects" command="AddLabelObject"
                            clean_command="RemoveAllLabelObjects" repeat_command="1"
                            number_of_elements_per_command="1" number_of_elements="0"
                            default_values="">
        <Documentation>The objects to label, by name; empty: every object.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ObjectLabelTexts" command="SetObjectLabelText"
                            clean_command="RemoveAllObjectLabelTexts" repeat_command="1"
                            number_of_elements_per_command="2" number_of_elements="0"
                            default_values="">
        <Documentation>(object, text) pairs: the label's text in place of the object's
          name (without its leading number, underscores as spaces).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LabelFontSize" command="SetLabelFontSize"
                            number_of_elements="1" default_values="12">
        <DoubleRangeDomain name="range" min="1" max="1000" />
      </DoubleVectorProperty>
      <StringVectorProperty name="LabelFont" command="SetLabelFont" number_of_elements="1"
                            default_values="sans-serif" />
      <IntVectorProperty name="LabelSide" command="SetLabelSide" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Left" />
          <Entry value="2" text="Right" />
        </EnumerationDomain>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="svg pdf eps png tif tiff" file_description="Line Drawing" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<?xml version="1.0" encoding="UTF-8"?>
<!--
SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
SPDX-License-Identifier: BSD-3-Clause

Server-manager XML of both RBFKNN filters and of the PCD, LAS, text-cloud and PLY readers
and writers (File > Open and File > Save Data, by the extensions .pcd, .las, .xyz ... and .ply). Property names are the C++ property
names, default_values the C++ initialisers and range domains the clamp macros of the
class headers (Testing/Python/TestRBFKNNPluginProperties.py checks all three).
The labels are the paraview.simple names: keep them stable.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <SourceProxy name="RBFKNNSmoothFilter" class="vtkRBFKNNSmoothFilter" label="RBF KNN Smooth">
      <Documentation
        long_help="Denoise a point cloud with an RBF k-nearest-neighbour kernel (after Morales, Wang and Zhang)."
        short_help="Point-cloud denoising with an RBF k-NN kernel.">
        Each point's k nearest neighbours within a search radius fill a small mapping
        matrix that a Gaussian mask weighs (Morales, Wang and Zhang, "Unstructured Point
        Cloud Surface Denoising and Decimation Using Distance RBF K-Nearest Neighbor
        Kernel", sections 3.1-3.3). In the default Tangent Plane mapping mode the
        neighbours are placed by their position in the local tangent plane and the point
        moves along its local normal only, to the smoothed height; in the paper's
        Distance mode they are placed by distance rank and the point moves to their
        weighted average. The radius is estimated from the sampling density
        near the cloud's centre. Points with too few neighbours (or, in the Statistical
        outlier mode, too far from them) are outliers. Any point set is accepted; the output is a
        polygonal point cloud (one vertex per point) with the point data carried, the
        array RBFKNNNeighborCount, and the radius in the field data RBFKNNRadius; on
        request also Normals and Curvature, RBFKNNDisplacement and RBFKNNOutlier.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The point cloud to smooth: any point set, or a composite dataset of point sets (smoothed block by block).</Documentation>
      </InputProperty>

      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
        number_of_elements="1" default_values="25">
        <IntRangeDomain name="range" min="1" />
        <Documentation>k, the size of each neighbourhood, the point itself included (at least 1). A larger k averages over more points and smooths more; it also sets the mapping matrix side m, the smallest odd m with m^2 >= k.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations"
        number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="1000" />
        <Documentation>How many smoothing passes run, each on the previous result. -1 (the default): automatic, the filter estimates the noise and makes passes until the points have moved by about that much (the estimate and the passes made are in the output's field data, RBFKNNEstimatedNoise and RBFKNNIterations). 0 moves nothing and only counts the neighbourhoods; the paper's figures use 4.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RemoveOutliers" command="SetRemoveOutliers"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Drop from the output the points that OutlierMode's test flags; when off, they pass through unmoved.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MappingMode" command="SetMappingMode"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Distance" />
          <Entry value="1" text="Tangent Plane" />
        </EnumerationDomain>
        <Documentation>How the neighbours fill the mapping matrix. Tangent Plane (the default): by their position in the local tangent plane; the point moves along the local normal only, so the sampling stays even. Distance (the paper, bit for bit): by distance rank; the point moves to the weighted average, which also slides points along the surface, so they clump and leave gaps. Use Tangent Plane, whether a decimation follows or not, and Distance only to reproduce or compare with the paper.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FeaturePreserving" command="SetFeaturePreserving"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Tangent Plane mapping: keep sharp edges. Each pass filters the points' normals bilaterally (3 rounds; neighbours' normals count by how close they are to the point's own, with a width of 20 degrees), so that normals near an edge turn to one face instead of blending two; a point with a neighbour whose normal is more than 20 degrees from its own then moves onto the tangent planes of its neighbours on its own face, the others as without the option. After 4 iterations the error near edges is about 0.45x that without it, the error overall 0.8-0.95x, for 1.1-1.3x the time.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="MappingMode" value="1" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle"
        number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="89" />
        <Documentation>Feature Preserving: the crease angle in degrees. Neighbours whose normal is more than this from a point's own are on another face; it is also the width of the normals' bilateral weight. Lower it for shallow creases, raise it for very noisy clouds.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="MappingMode" value="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="OutlierMode" command="SetOutlierMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Neighbor Count" />
          <Entry value="1" text="Statistical" />
        </EnumerationDomain>
        <Documentation>How outliers are found. Neighbor Count (the paper): fewer than OutlierThreshold neighbours within the radius; it only catches isolated points. Statistical: a mean distance to the k nearest neighbours more than OutlierDeviations standard deviations above the cloud's mean, decided once on the input; it also catches outliers close to a compact object.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutlierThreshold" command="SetOutlierThreshold"
        number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Neighbor Count outlier mode: a point with fewer neighbours than this within the radius (itself included) is an outlier. A larger threshold flags more points; 0 and 1 flag none.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="OutlierMode" value="0" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="OutlierDeviations" command="SetOutlierDeviations"
        number_of_elements="1" default_values="3.0">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>Statistical outlier mode: how many standard deviations above the cloud's mean a point's mean neighbour distance may lie. A smaller value removes more points.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="OutlierMode" value="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="ComputeNormals" command="SetComputeNormals"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Add the point arrays Normals (the active normals: shade the cloud with them, or pass them to meshing) and Curvature (the surface variation lambda_3 / (lambda_1 + lambda_2 + lambda_3), 0 on flat parts, up to 1/3; threshold it to find edges and noise): the plane of each output point's k nearest output points within the radius. With NumberOfIterations 0 the filter only estimates normals.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NormalOrientationMode" command="SetNormalOrientationMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Viewpoint" />
          <Entry value="2" text="Consistent" />
        </EnumerationDomain>
        <Documentation>How the normals are signed. None: each on its own (its largest component positive), so neighbours may disagree. Viewpoint: every normal faces the Viewpoint, e.g. the scanner of a range scan. Consistent: propagated over the neighbour graph so that neighbours agree, each connected part pointing outward (closed surfaces); one process only.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="ComputeNormals" value="1" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="Viewpoint" command="SetViewpoint"
        number_of_elements="3" default_values="0.0 0.0 0.0">
        <Documentation>Viewpoint orientation: the point every normal faces, in data units (a range scan's scanner position).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="and">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="ComputeNormals" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="NormalOrientationMode" value="1" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseScannerPosition" command="SetUseScannerPosition"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Viewpoint orientation: face the scanner position the data carries instead of the Viewpoint above. A 3-component point array ScannerPosition orients each point towards its own scanner (a cloud merged from several scans); else a 3-component field array ScannerPosition (the PCD reader makes it from the file's VIEWPOINT; the sample has one) is the viewpoint. Without either, the Viewpoint.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="and">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="ComputeNormals" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="NormalOrientationMode" value="1" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeDisplacement" command="SetComputeDisplacement"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add the point array RBFKNNDisplacement, the vector from each point's input position to its output position (data units), to see how far the smoothing moved it.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeOutlierFlags" command="SetComputeOutlierFlags"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add the point array RBFKNNOutlier, 1 for the points judged outliers and 0 for the others. With RemoveOutliers off, colour or threshold by it instead of losing the outliers.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="KernelSize" command="SetKernelSize"
        number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="99" />
        <Documentation>g, the side of the Gaussian mask in matrix cells: odd and at most the matrix side m (an even value is lowered to the odd one below, a larger one to m, with a warning). A larger mask reaches farther neighbours.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SigmaScale" command="SetSigmaScale"
        number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
        <Documentation>The Gaussian's sigma is SigmaScale times k'/k matrix cells (k' the neighbours found). A larger value spreads the weight over farther neighbours and smooths more.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Radius" command="SetRadius"
        number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A fixed search radius in data units; 0 (the default) estimates it from the sampling density. A larger radius finds more neighbours and flags fewer outliers.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="InitialRadius" command="SetInitialRadius"
        number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>r0, the first radius of the estimation (Radius 0 only), in units of the cloud's standard deviation.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RadiusStep" command="SetRadiusStep"
        number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-9" />
        <Documentation>The step of the radius estimation (Radius 0 only), in units of the cloud's standard deviation. A larger step rounds the radius up more coarsely.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision" command="SetOutputPointsPrecision"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
          <Entry value="2" text="Same as input" />
        </EnumerationDomain>
        <Documentation>The output points' precision. Same as input: float for float input, double otherwise.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ThreadingPolicy" command="SetThreadingPolicy"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All cores" />
          <Entry value="1" text="As configured" />
        </EnumerationDomain>
        <Documentation>How the filter uses threads. All cores: a parallel vtkSMPTools backend even where VTK's active one is Sequential, on all the cores, or under MPI on the node's cores divided among the ranks on that node. As configured: vtkSMPTools as the application or the VTK_SMP_BACKEND_IN_USE and VTK_SMP_MAX_THREADS variables set it. The output is the same either way.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ComputedRadius" command="GetComputedRadius"
        information_only="1" panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>The search radius of the last run, in data units.</Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Point Cloud" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="GridDecimatePoints" class="vtkGridDecimatePoints" label="Grid Decimate Points">
      <Documentation
        long_help="Decimate a point cloud on a semi-rigid grid with k-nearest-neighbour support (Morales, Wang and Zhang)."
        short_help="Point-cloud decimation on a grid.">
        A regular grid of (u+1) x (v+1) x (w+1) nodes spans the bounding box; every node
        with support points within the radius gives one output point, the mean of its k
        nearest (Morales, Wang and Zhang, section 4). The grid is never allocated, so
        fine grids are cheap. Point data is reduced over each support set: floating-point
        arrays averaged, normals averaged and re-normalized, single-component integer
        arrays (labels) by majority, multi-component integer arrays (colours) by rounded
        mean. Adds SupportCount, and the field data GridDecimateRadius, GridSpacing and
        GridResolution (the grid used).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The point cloud to decimate: any point set, or a composite dataset of point sets (decimated block by block).</Documentation>
      </InputProperty>

      <IntVectorProperty name="GridSizing" command="SetGridSizing"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Resolution" />
          <Entry value="1" text="Spacing" />
          <Entry value="2" text="Target Count" />
        </EnumerationDomain>
        <Documentation>How the grid is chosen: Resolution, by Grid Resolution intervals per axis; Spacing, by a cell size in data units (vtkVoxelGrid's Leaf Size); Target Count, the grid giving the most output points at most Target Number Of Points.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GridResolution" command="SetGridResolution"
        number_of_elements="3" default_values="50 50 50">
        <IntRangeDomain name="range" min="1 1 1" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GridSizing" value="0" />
        </Hints>
        <Documentation>T = (u, v, w), the number of grid intervals along x, y and z (each at least 1). A finer grid keeps more points; the output has at most (u+1)(v+1)(w+1).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Spacing" command="SetSpacing"
        number_of_elements="3" default_values="0 0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GridSizing" value="1" />
        </Hints>
        <Documentation>The cell size along x, y and z in data units, as vtkVoxelGrid's Leaf Size: floor(range / Spacing) intervals per axis (at least 1), so the spacing used is at least this. Each component must be greater than 0. A smaller spacing keeps more points.</Documentation>
      </DoubleVectorProperty>

      <IdTypeVectorProperty name="TargetNumberOfPoints" command="SetTargetNumberOfPoints"
        number_of_elements="1" default_values="10000">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GridSizing" value="2" />
        </Hints>
        <Documentation>The most output points (at least 1): among grids of cubic cells, the one with the largest output count at most this; it usually lands within a few percent below. A larger value keeps more points. Serial runs only.</Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
        number_of_elements="1" default_values="25">
        <IntRangeDomain name="range" min="1" />
        <Documentation>k, the largest support set of a node (at least 1). A larger k averages more points into each output point.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MinimumSupport" command="SetMinimumSupport"
        number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" />
        <Documentation>A node with fewer support points gives no output point. A larger value drops nodes over sparse regions and stray points.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RadiusMode" command="SetRadiusMode"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Grid Radius" />
          <Entry value="1" text="Density Radius" />
        </EnumerationDomain>
        <Documentation>How the support radius is chosen when Radius is 0: Grid Radius, |h|/3 with h the grid spacing (the paper's r_bin); Density Radius, the smoothing filter's radius estimated from the sampling density.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Radius" command="SetRadius"
        number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A fixed support radius in data units; when greater than 0 it overrides RadiusMode. A larger radius gathers farther points into each node.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="InitialRadius" command="SetInitialRadius"
        number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RadiusMode" value="1" />
        </Hints>
        <Documentation>r0 of the density radius search, in units of the cloud's standard deviation.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RadiusStep" command="SetRadiusStep"
        number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-9" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RadiusMode" value="1" />
        </Hints>
        <Documentation>The step of the density radius search, in units of the cloud's standard deviation.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SearchStrategy" command="SetSearchStrategy"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Binning" />
          <Entry value="1" text="Locator" />
        </EnumerationDomain>
        <Documentation>How each node's support set is found; both give the same output, bit for bit. Binning (the default): every point is binned to the nodes within the radius, no search structure. Locator: every candidate node queries a k-d tree (vtkKdTreePointLocator).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision" command="SetOutputPointsPrecision"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
          <Entry value="2" text="Same as input" />
        </EnumerationDomain>
        <Documentation>The output points' precision. Same as input: float for float input, double otherwise.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ThreadingPolicy" command="SetThreadingPolicy"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All cores" />
          <Entry value="1" text="As configured" />
        </EnumerationDomain>
        <Documentation>How the filter uses threads. All cores: a parallel vtkSMPTools backend even where VTK's active one is Sequential, on all the cores, or under MPI on the node's cores divided among the ranks on that node. As configured: vtkSMPTools as the application or the VTK_SMP_BACKEND_IN_USE and VTK_SMP_MAX_THREADS variables set it. The output is the same either way.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ComputedRadius" command="GetComputedRadius"
        information_only="1" panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>The support radius of the last run, in data units.</Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Point Cloud" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="RBFKNNPCDReader" class="vtkRBFKNNPCDReader" label="PCD Reader">
      <Documentation
        long_help="Read a PCD file (PCL's Point Cloud Data format, v0.5 to v0.7; DATA ascii, binary or binary_compressed)."
        short_help="Read PCL's PCD point-cloud files.">
        Reads PCL's Point Cloud Data files into a point cloud with one vertex per point:
        x y z as the points (float or double as stored), normal_x normal_y normal_z as
        Normals, rgb and rgba as the unsigned char colours RGB and RGBA (shown as true
        colours), curvature as Curvature, every other field (intensity, label ...) as
        an array of its name with COUNT components. The VIEWPOINT comes as the field
        data Viewpoint (tx ty tz qw qx qy qz) and ScannerPosition (tx ty tz). An
        organized cloud gives all its WIDTH x HEIGHT points, NaN points included. A
        truncated or corrupt file is an error with an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0"
        number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The PCD file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="pcd" file_description="PCL Point Cloud Data" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RBFKNNLASReader" class="vtkRBFKNNLASReader" label="LAS Reader">
      <Documentation
        long_help="Read an uncompressed LAS 1.0-1.4 LiDAR point cloud (point formats 0-10)."
        short_help="Read a LAS point cloud.">
        Reads ASPRS LAS files, versions 1.0 to 1.4, point data record formats 0 to 10,
        uncompressed, into a polygonal point cloud with one vertex per point. Coordinates are
        the file's integers times its scale plus its offset, in double precision, so that
        coordinates far from the origin keep the file's precision. The standard dimensions
        become point arrays: Intensity, ReturnNumber, NumberOfReturns, ScanDirectionFlag,
        EdgeOfFlightLine, Classification, ClassificationFlags, ScannerChannel (formats 6-10),
        ScanAngle (degrees), UserData, PointSourceId, GpsTime, RGB (the file's 16-bit values:
        colour by it with Map Scalars on) and NIR. Extra bytes are skipped with a warning. A
        truncated or corrupt file is an error with an empty output. LAZ (compressed) files
        cannot be read: decompress them first with laszip or PDAL (pdal translate in.laz
        out.las).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The LAS file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="las" file_description="LAS LiDAR point cloud" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="RBFKNNTextReader" class="vtkRBFKNNTextReader" label="Text Point Cloud Reader">
      <Documentation
        long_help="Read a point cloud stored as text: XYZ, CSV or Leica PTS, one point a line."
        short_help="Read an XYZ, CSV or PTS point cloud.">
        Reads a table of numbers, one point a line, into a point cloud with one vertex per
        point (unlike ParaView's CSV reader, which makes a table): values separated by
        commas, semicolons or blanks; a header line (x,y,z, X Y Z, CloudCompare's //X,Y,Z,
        # x y z, quoted) names the columns: nx ny nz become Normals, r g b (red green blue)
        the unsigned char colours RGB, intensity Intensity, any other column an array of
        its name. Without a header, 3 columns are x y z, 4 add Intensity, 6 add Normals
        (unit vectors) or RGB (integers 0-255), 7 are Leica's x y z intensity r g b. A PTS
        count line is checked against the points. The points are double when float would
        change the values (UTM coordinates), else float. A line that is not numbers is an
        error naming it, with an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The text file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="xyz pts asc txt csv"
          file_description="Point cloud as text, x y z columns (XYZ, CSV, PTS)" />
      </Hints>
    </SourceProxy>

    <!-- ParaView has its own PLY reader (polygons, points, normals, colours, texture
    coordinates): this one has its own label and file_description, so that File > Open
    offers both for .ply. -->
    <SourceProxy name="RBFKNNPLYReader" class="vtkRBFKNNPLYReader" label="PLY Point Cloud Reader">
      <Documentation
        long_help="Read the vertices of a PLY file (ascii, binary_little_endian or binary_big_endian) with every vertex property."
        short_help="Read a PLY point cloud, every vertex property kept.">
        Reads the vertex element of a PLY 1.0 file into a point cloud with one vertex per
        point: x y z as the points (float, or double if the file's are not all float),
        nx ny nz (or normal_x ...) as Normals, red green blue [alpha] (or r g b,
        diffuse_red ...) of uchar as the colours RGB or RGBA (shown as true colours),
        NAME_0 NAME_1 ... as one array NAME of as many components, every other property
        (confidence, intensity ...) as an array of its name and type. Faces, edges and
        every other element are skipped: a mesh gives its vertices. Comments come as
        the field data Comments. A truncated or corrupt file is an error with an empty
        output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0"
        number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The PLY file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply" file_description="PLY point cloud, every vertex property" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="RBFKNNPCDWriter" class="vtkRBFKNNPCDWriter" label="PCD Writer">
      <Documentation short_help="Write a point set as a PCD file (PCL's Point Cloud Data format).">
        Writes the points as x y z (float or double as they are), Normals as normal_x
        normal_y normal_z, unsigned char RGB and RGBA packed as PCL's rgb and rgba,
        Curvature as curvature and every other numeric point-data array as a field of
        its name, with the VIEWPOINT from the field data Viewpoint or ScannerPosition.
        Cells are not written. Serial: under MPI each rank writes its own piece.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The point set to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The PCD file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="DataMode" command="SetDataMode" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ascii" />
          <Entry value="1" text="Binary" />
        </EnumerationDomain>
        <Documentation>DATA binary (the default: smaller, faster, exact) or ascii (text; floating-point values in the shortest form that reads back to the same bits).</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <WriterFactory extensions="pcd" file_description="PCL Point Cloud Data" />
      </Hints>
    </WriterProxy>

    <WriterProxy name="RBFKNNLASWriter" class="vtkRBFKNNLASWriter" label="LAS Writer">
      <Documentation
        long_help="Write a point cloud as an uncompressed LAS 1.2 or 1.4 file."
        short_help="Write a LAS point cloud.">
        Writes the points of a point set (not its cells) as LAS 1.2 (point formats 0-3) or
        LAS 1.4 (formats 6-8), the format chosen from the GpsTime, RGB and NIR arrays. The
        point arrays the LAS reader makes are written where present (Intensity,
        ReturnNumber, Classification, RGB ...); other arrays are not. The offset is the
        minimum of the bounds, the scale the smallest power of ten that fits the largest
        extent into 1e9 steps (0.001 or finer up to an extent of 1e6 data units).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The point set to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The LAS file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileVersion" command="SetFileVersion"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LAS 1.2" />
          <Entry value="1" text="LAS 1.4" />
        </EnumerationDomain>
        <Documentation>LAS 1.2 (point formats 0-3, read by every LAS reader) or LAS 1.4 (formats 6-8: 15 returns, 256 classes, the scanner channel, a finer scan angle).</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <WriterFactory extensions="las" file_description="LAS LiDAR point cloud" />
      </Hints>
    </WriterProxy>

    <WriterProxy name="RBFKNNTextWriter" class="vtkRBFKNNTextWriter" label="Text Point Cloud Writer">
      <Documentation
        long_help="Write a point set as a text point cloud: a header line and one line a point."
        short_help="Write an XYZ or CSV point cloud.">
        Writes the points as x y z, Normals as nx ny nz, unsigned char RGB and RGBA as r g
        b [a] and every other numeric point-data array as a column of its name (name_0,
        name_1 .. for several components), after a header line naming the columns, values
        in the shortest form that reads back to the same bits. The Text Point Cloud Reader
        reads it back with the same arrays. Cells are not written. Serial: under MPI each
        rank writes its own piece.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The point set to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The text file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Separator" command="SetSeparator" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="By extension" />
          <Entry value="1" text="Comma" />
          <Entry value="2" text="Space" />
        </EnumerationDomain>
        <Documentation>How the values of a line are separated: by the file's extension (commas for .csv, spaces otherwise), commas or spaces.</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <WriterFactory extensions="xyz csv" file_description="Point cloud as text, x y z columns" />
      </Hints>
    </WriterProxy>

    <WriterProxy name="RBFKNNPLYWriter" class="vtkRBFKNNPLYWriter" label="PLY Point Cloud Writer">
      <Documentation
        long_help="Write a point set as a PLY point cloud with every point-data array."
        short_help="Write a PLY point cloud, every point array kept.">
        Writes the points as the PLY vertex element: x y z (float or double as they are),
        the normals as nx ny nz, unsigned char RGB or RGBA colours as red green blue
        [alpha], every other numeric point-data array as properties of its name and type
        (NAME_0 NAME_1 ... for several components; 64-bit integers as double), the field
        data Comments as comments. Cells are not written. The PLY Point Cloud Reader reads
        it back bit for bit. Serial: under MPI each rank writes its own piece.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The point set to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The PLY file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="DataMode" command="SetDataMode" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ascii" />
          <Entry value="1" text="Binary" />
        </EnumerationDomain>
        <Documentation>format binary_little_endian (the default: smaller, faster, exact) or ascii (text; floating-point values in the shortest form that reads back to the same bits).</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <WriterFactory extensions="ply" file_description="PLY point cloud, every point array" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

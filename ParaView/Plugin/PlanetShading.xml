<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PlanetSphere" class="vtkPlanetSphereSource" label="Planet Sphere">
      <Documentation short_help="A uv sphere with the planet layers' texture coordinates, in pieces.">
        A sphere of 2N x N quads with point normals and texture coordinates
        "TextureCoordinates" (u from 0 at +x towards +y, v = 0.5 + latitude /
        180: the bundled maps' layout), about Center with Radius. Unlike a
        Sphere with Texture Map to Sphere, it is distributed-safe: each rank
        makes its latitude bands, with ghost cells when a filter downstream
        (Tangent Space) asks for them, so every rank gets one process's
        coordinates and frames. Show it as Planet with Texture Coordinates set
        to TextureCoordinates.
      </Documentation>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="128">
        <IntRangeDomain name="range" min="2" max="16384"/>
        <Documentation>Latitude bands N: 2N x N quads.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-30"/>
        <Documentation>The sphere's radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3" default_values="0 0 0">
        <Documentation>The sphere's centre.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
    <SourceProxy name="PlanetGraticule" class="vtkPlanetGraticuleSource" label="Planet Graticule">
      <Documentation short_help="Meridians and parallels on a sphere.">
        Meridians every Spacing degrees and parallels every Spacing degrees as
        polylines on a sphere of Radius (just above a unit planet by default),
        longitude LongitudeAtX along +x (-180 for a sphere whose u starts at
        +x, 0 for grids in geographic coordinates). Each line has a cell array
        Longitude or Latitude. The second output, Labels, has a point per line
        with the string array Label (e.g. 30°E): show it with Point Labels.
      </Documentation>
      <OutputPort name="Lines" index="0"/>
      <OutputPort name="Labels" index="1"/>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0.1" max="180"/>
        <Documentation>Degrees between lines.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Step" command="SetStep" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="30"/>
        <Documentation>Degrees between a line's points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1.0005">
        <DoubleRangeDomain name="range" min="1e-30"/>
        <Documentation>The sphere's radius (a little above the planet's).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LongitudeAtX" command="SetLongitudeAtX" number_of_elements="1" default_values="-180">
        <Documentation>The longitude along +x, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelLatitude" command="SetLabelLatitude" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-90" max="90"/>
        <Documentation>The latitude at which the meridians are labelled.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelLongitude" command="SetLabelLongitude" number_of_elements="1" default_values="0">
        <Documentation>The longitude at which the parallels are labelled.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
    <SourceProxy name="PlanetCoastlines" class="vtkPlanetShorelineReader" label="Planet Coastlines">
      <Documentation short_help="Coastlines, borders or rivers from a GMT multi-segment file.">
        Lines of longitude and latitude from a GMT multi-segment text file, as
        `gmt coast -M -W -Dl` writes the GSHHG shorelines from Debian's
        gmt-gshhg packages (`-N1` national borders, `-I1` rivers), as polylines
        on a sphere of Radius, LongitudeAtX along +x.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The GMT multi-segment text file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1.0005">
        <DoubleRangeDomain name="range" min="1e-30"/>
        <Documentation>The sphere's radius (a little above the planet's).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LongitudeAtX" command="SetLongitudeAtX" number_of_elements="1" default_values="-180">
        <Documentation>The longitude along +x, degrees.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="gmt" file_description="GMT multi-segment lines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="TangentSpace" class="vtkTangentSpaceFilter" label="Tangent Space">
      <Documentation long_help="Per-point tangent frames (Tangents, Binormals, Normals) from the texture coordinates, for normal mapping."
                     short_help="Tangent frames from texture coordinates.">
        Computes for every point of a polygonal mesh with point texture
        coordinates an orthonormal tangent frame: T along +u of the texture,
        B along +v, N the normal (input normals, or area-weighted ones from the
        faces). Periodic seams (a sphere mapped by longitude) are cut, mirrored
        vertices split and seam columns welded, so the frames are continuous.
        Bad input (NaN, degenerate triangles, zero normals) is repaired and
        counted; the counts are in the output's field data
        (TangentSpace... arrays, shown in the Information panel) and in the
        read-only properties below. On distributed data the filter asks for
        one level of ghost cells and uses them, so frames on piece boundaries
        equal a single-process run; without ghost cells upstream it warns once.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A polygonal mesh with point texture coordinates (2 or 3 components).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Weighting" command="SetWeighting" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Area"/>
          <Entry value="2" text="Angle"/>
        </EnumerationDomain>
        <Documentation>How triangle contributions are summed on a vertex: Uniform (the plain sum of unnormalised per-triangle tangents, fastest), Area (unit tangents weighted by area) or Angle (by the triangle's angle at the vertex; the default, 7x more accurate on a uv sphere).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitMirroredVertices" command="SetSplitMirroredVertices" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split a vertex whose triangles disagree on handedness (mirrored uv) into one point per side, so the mirrored halves do not cancel.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeldSeams" command="SetWeldSeams" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Give points that share a position and a normal but carry different texture coordinates (a uv sphere's seam column) one tangent frame when their handedness and tangents agree.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CutPeriodicSeams" command="SetCutPeriodicSeams" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Cut periodic seams in u: polygons whose u runs from about 1 back to 0 (a sphere mapped by longitude) get copies of their low corners with u + 1, so the texture and the frames are continuous; a shared pole point gets one copy per polygon.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CutPeriodicSeamsInV" command="SetCutPeriodicSeamsInV" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>The same cut in v.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TangentsWithHandedness" command="SetTangentsWithHandedness" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Emit 4-component tangents (xyz + handedness w = +/-1, glTF style) instead of 3.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeBinormals" command="SetComputeBinormals" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Emit the Binormals array (not needed with 4-component tangents).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairCountsInFieldData" command="SetRepairCountsInFieldData" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the repair counts to the output's field data, one array each (TangentSpaceSkippedTriangles, ...).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="SkippedTriangles" command="GetNumberOfSkippedTriangles" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Triangles without usable uv or area, or with NaN/Inf (last execution, this process).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NonFiniteTriangles" command="GetNumberOfNonFiniteTriangles" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Triangles with a NaN/Inf position, normal or uv.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="PointsRepairedFromNeighbors" command="GetNumberOfPointsRepairedFromNeighbors" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points whose tangent was taken from their neighbours (the poles of a uv sphere).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="PointsWithDefaultTangent" command="GetNumberOfPointsWithDefaultTangent" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points left with a default perpendicular to the normal.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="RepairedNormals" command="GetNumberOfRepairedNormals" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Input normals that were unusable and replaced.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="SplitPoints" command="GetNumberOfSplitPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points added by splitting mirrored vertices.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="WeldedPoints" command="GetNumberOfWeldedPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points whose frame was shared across a seam.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="SeamCells" command="GetNumberOfSeamCells" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Polygons that crossed a periodic seam.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="SeamPoints" command="GetNumberOfSeamPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points added to cut the seams.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="PolePoints" command="GetNumberOfPolePoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points added at shared poles.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="PlanetShading"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <RepresentationProxy name="PlanetRepresentation"
                         class="vtkPlanetRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        Draws the surface with PlanetShading's layered planet shading
        (vtkCompositePlanetMapper): day colour, city lights on the night side,
        clouds with density and shadows, a tangent-space normal map, ocean
        glint, planetary photometry and aerial perspective. The mesh needs
        point texture coordinates (equirectangular for the bundled maps), or
        Spherical Texture Coordinates on; a normal map needs the Tangent Space
        filter's frames.
      </Documentation>
      <ProxyProperty name="PlanetDayTexture" command="SetDayTexture" null_on_empty="1" panel_widget="texture_selector">
        <ProxyGroupDomain name="groups">
          <Group name="textures"/>
        </ProxyGroupDomain>
        <Documentation>Day colour (sRGB): the surface lit by the sun. Pick or load an image in the texture list.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="PlanetNightTexture" command="SetNightTexture" null_on_empty="1" panel_widget="texture_selector">
        <ProxyGroupDomain name="groups">
          <Group name="textures"/>
        </ProxyGroupDomain>
        <Documentation>City lights (sRGB), emissive on the night side only.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="PlanetCloudTexture" command="SetCloudTexture" null_on_empty="1" panel_widget="texture_selector">
        <ProxyGroupDomain name="groups">
          <Group name="textures"/>
        </ProxyGroupDomain>
        <Documentation>Cloud colour (sRGB), lit by the geometric normal.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="PlanetCloudMaskTexture" command="SetCloudMaskTexture" null_on_empty="1" panel_widget="texture_selector">
        <ProxyGroupDomain name="groups">
          <Group name="textures"/>
        </ProxyGroupDomain>
        <Documentation>Cloud density (linear, red channel, 0..1). Without it: the cloud texture's alpha or luminance.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="PlanetNormalMapTexture" command="SetNormalMapTexture" null_on_empty="1" panel_widget="texture_selector">
        <ProxyGroupDomain name="groups">
          <Group name="textures"/>
        </ProxyGroupDomain>
        <Documentation>Tangent-space normal map (linear); needs the Tangent Space filter's frames (or spherical texture coordinates).</Documentation>
      </ProxyProperty>
      <ProxyProperty name="PlanetWaterMaskTexture" command="SetWaterMaskTexture" null_on_empty="1" panel_widget="texture_selector">
        <ProxyGroupDomain name="groups">
          <Group name="textures"/>
        </ProxyGroupDomain>
        <Documentation>Water mask (linear, red channel): 1 water, 0 land; the ocean glint shows only on water.</Documentation>
      </ProxyProperty>
      <StringVectorProperty name="PlanetDayFile" command="SetDayFile" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>Day colour from a map file of any size (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL: any global plate carree raster GDAL reads), read as tiles; wins over the texture. Each rank reads only the tiles its piece shows.</Documentation>
        <Hints><FileChooser extensions="tif tiff jp2 img cub vrt png jpg" file_description="Global map"/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="PlanetNightFile" command="SetNightFile" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>City lights from a map file of any size (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL: any global plate carree raster GDAL reads), read as tiles; wins over the texture. Each rank reads only the tiles its piece shows.</Documentation>
        <Hints><FileChooser extensions="tif tiff jp2 img cub vrt png jpg" file_description="Global map"/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="PlanetCloudFile" command="SetCloudFile" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>Cloud colour from a map file of any size (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL: any global plate carree raster GDAL reads), read as tiles; wins over the texture. Each rank reads only the tiles its piece shows.</Documentation>
        <Hints><FileChooser extensions="tif tiff jp2 img cub vrt png jpg" file_description="Global map"/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="PlanetCloudMaskFile" command="SetCloudMaskFile" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>Cloud density from a map file of any size (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL: any global plate carree raster GDAL reads), read as tiles; wins over the texture. Each rank reads only the tiles its piece shows.</Documentation>
        <Hints><FileChooser extensions="tif tiff jp2 img cub vrt png jpg" file_description="Global map"/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="PlanetNormalMapFile" command="SetNormalMapFile" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>Normal map from a map file of any size (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL: any global plate carree raster GDAL reads), read as tiles; wins over the texture. Each rank reads only the tiles its piece shows.</Documentation>
        <Hints><FileChooser extensions="tif tiff jp2 img cub vrt png jpg" file_description="Global map"/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="PlanetWaterMaskFile" command="SetWaterMaskFile" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>Water mask from a map file of any size (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL: any global plate carree raster GDAL reads), read as tiles; wins over the texture. Each rank reads only the tiles its piece shows.</Documentation>
        <Hints><FileChooser extensions="tif tiff jp2 img cub vrt png jpg" file_description="Global map"/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="TilesRead" command="GetNumberOfTilesRead" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Tiles this process's tiled layers have read (on the server's first rank, or each rank in a symmetric pvbatch).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TilesResident" command="GetNumberOfResidentTiles" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Tiles this process's tiled layers hold on the GPU.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TileCacheSize" command="SetTileCacheSize" number_of_elements="1" default_values="256" panel_visibility="advanced">
        <IntRangeDomain name="range" min="4" max="4096"/>
        <Documentation>GPU memory of each tiled layer's cache, in MiB (per rank).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NightLightGain" command="SetNightLightGain" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Brightness of the city lights.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TwilightWidth" command="SetTwilightWidth" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>Width of the band in which city lights fade in, as the cosine of the sun's elevation below the horizon (0.1 is about 6 degrees).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NormalMapStrength" command="SetNormalMapStrength" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Scale of the normal map's tangential components (0 = flat).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NormalMapGreenUp" command="SetNormalMapGreenUp" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Green channel convention of the normal map: on for OpenGL maps (green = +v), off for DirectX maps (green = -v).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GlintColor" command="SetGlintColor" number_of_elements="3" default_values="0.5 0.44 0.4" panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of the ocean glint (linear; Celestia's Earth: 0.50, 0.44, 0.40).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GlintPower" command="SetGlintPower" number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Specular power of the ocean glint (Celestia's Earth: 120).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GlintFromDayAlpha" command="SetGlintFromDayAlpha" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Take the water mask from the day image's alpha (4-component day images).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CloudShadowStrength" command="SetCloudShadowStrength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>How much a cloud of density 1 darkens the sunlit surface under it (0: no shadows, no shadow code).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudHeight" command="SetCloudHeight" number_of_elements="1" default_values="7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Height of the cloud shell, in the unit of Planet Radius (km on the Earth).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlanetRadius" command="SetPlanetRadius" number_of_elements="1" default_values="6371" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-30"/>
        <Documentation>Physical radius of the planet, in the unit of Cloud Height; only their ratio is used.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Photometry" command="SetPhotometry" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lambert"/>
          <Entry value="1" text="Lunar-Lambert"/>
          <Entry value="2" text="Lommel-Seeliger"/>
        </EnumerationDomain>
        <Documentation>How the surface scatters light: Lambert (the Earth), Lunar-Lambert (McEwen; the Moon and Mars), Lommel-Seeliger.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SphericalTextureCoordinates" command="SetSphericalTextureCoordinates" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Compute equirectangular texture coordinates per pixel from the direction to the model's centre (any closed mesh around the centre, no seam); the normal map then needs no tangent frames.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SphericalLongitudeAtX" command="SetSphericalLongitudeAtX" number_of_elements="1" default_values="-180" panel_visibility="advanced">
        <Documentation>With spherical texture coordinates: the map longitude along the model's +x. -180 for a sphere whose u starts at +x (the default); 0 for grids in geographic coordinates, as the NetCDF reader makes them with Spherical Coordinates on.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DataLayer" command="SetDataLayerMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Below the clouds"/>
          <Entry value="1" text="Above the clouds"/>
          <Entry value="2" text="Multiply the day colour"/>
        </EnumerationDomain>
        <Documentation>When coloured by an array (Coloring), the array's colours are the data layer: blended over the day colour and lit by the sun, below or above the clouds; or, VTK's way, they multiply the day colour.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DataOpacity" command="SetDataOpacity" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The data layer's opacity over the day colour (times the colour map's own opacity).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DataNanTransparent" command="SetDataNanTransparent" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>NaN values (a model's fill values) show the day map.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DataTransparentOutsideRange" command="SetDataTransparentOutsideRange" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Values outside the colour map's range show the day map (a lookup table only; a colour transfer function warns).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PackPlanetLayers" command="SetPackLayers" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Pack each mask into its colour layer's alpha when lossless (fewer texture reads).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PlanetAtmosphere" command="SetAtmosphere" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Earth"/>
          <Entry value="2" text="Mars"/>
        </EnumerationDomain>
        <Documentation>Aerial perspective: the surface seen through the air, and the sun reaching it through the air (vtkPlanetAtmosphere's presets). The sun is the first light that is on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AtmosphereModelRadius" command="SetAtmosphereModelRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The planet's radius in model units (the air is scaled to it); 0, the default: the data's own radius (half its largest extent), so a radius-0.5 Sphere or a 6371 km model grid gets its air.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AtmosphereExposure" command="SetAtmosphereExposure" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Exposure of the atmosphere's tone curve.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AtmosphereScattering" command="SetAtmosphereScatteringModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single scattering"/>
          <Entry value="1" text="Precomputed (all orders)"/>
        </EnumerationDomain>
        <Documentation>The atmosphere's model: single scattering, or tables of all scattering orders with ozone and the sky's light on the ground (more exact, slower on a software renderer; docs/atmosphere.md).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SkyShell" command="SetSkyShell" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          With an atmosphere, draw the glow around the limb (the sky shell) too.
          Drawn only when one process renders the view; with more ranks it is
          left out with a warning (the aerial perspective is still drawn).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Sun" command="SetSun" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off (the view's lights)"/>
          <Entry value="1" text="Direction"/>
          <Entry value="2" text="UTC"/>
        </EnumerationDomain>
        <Documentation>
          The sun: one directional light in the view that alone lights the
          planet, so its night side and city lights show (the view's light kit
          lights it all round otherwise). From above SunLongitude, SunLatitude,
          or where the sun stands at SunUTC; it turns with the representation.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SunLongitude" command="SetSunLongitude" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-180" max="180"/>
        <Documentation>With Sun "Direction": the longitude (east, degrees) where the sun is overhead.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SunLatitude" command="SetSunLatitude" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-90" max="90"/>
        <Documentation>With Sun "Direction": the latitude (degrees) where the sun is overhead.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SunUTC" command="SetSunUTC" number_of_elements="1" default_values="2024-03-20T12:00:00Z">
        <Documentation>With Sun "UTC": the instant, ISO 8601 (e.g. 2024-06-21T06:00:00Z); the Earth's sun (vtkSunEphemeris).</Documentation>
      </StringVectorProperty>
    </RepresentationProxy>
    <Extension name="GeometryRepresentation">
      <Documentation>Adds "Planet" to the representation types.</Documentation>
      <RepresentationType subproxy="PlanetRepresentation" text="Planet"/>
      <SubProxy>
        <Proxy name="PlanetRepresentation" proxygroup="representations" proxyname="PlanetRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Planet">
            <Property name="PlanetDayTexture"/>
            <Property name="PlanetNightTexture"/>
            <Property name="PlanetCloudTexture"/>
            <Property name="PlanetCloudMaskTexture"/>
            <Property name="PlanetNormalMapTexture"/>
            <Property name="PlanetWaterMaskTexture"/>
            <Property name="PlanetDayFile"/>
            <Property name="PlanetNightFile"/>
            <Property name="PlanetCloudFile"/>
            <Property name="PlanetCloudMaskFile"/>
            <Property name="PlanetNormalMapFile"/>
            <Property name="PlanetWaterMaskFile"/>
            <Property name="TileCacheSize"/>
            <Property name="TilesRead"/>
            <Property name="TilesResident"/>
            <Property name="NightLightGain"/>
            <Property name="TwilightWidth"/>
            <Property name="NormalMapStrength"/>
            <Property name="NormalMapGreenUp"/>
            <Property name="GlintColor"/>
            <Property name="GlintPower"/>
            <Property name="GlintFromDayAlpha"/>
            <Property name="CloudShadowStrength"/>
            <Property name="CloudHeight"/>
            <Property name="PlanetRadius"/>
            <Property name="Photometry"/>
            <Property name="SphericalTextureCoordinates"/>
            <Property name="SphericalLongitudeAtX"/>
            <Property name="DataLayer"/>
            <Property name="DataOpacity"/>
            <Property name="DataNanTransparent"/>
            <Property name="DataTransparentOutsideRange"/>
            <Property name="PackPlanetLayers"/>
            <Property name="PlanetAtmosphere"/>
            <Property name="AtmosphereModelRadius"/>
            <Property name="AtmosphereExposure"/>
            <Property name="AtmosphereScattering"/>
            <Property name="SkyShell"/>
            <Property name="Sun"/>
            <Property name="SunLongitude"/>
            <Property name="SunLatitude"/>
            <Property name="SunUTC"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Planet"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds "Planet" to the representation types of unstructured data (a model grid from a reader, e.g. NetCDF).</Documentation>
      <RepresentationType subproxy="PlanetRepresentation" text="Planet"/>
      <SubProxy>
        <Proxy name="PlanetRepresentation" proxygroup="representations" proxyname="PlanetRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Planet">
            <Property name="PlanetDayTexture"/>
            <Property name="PlanetNightTexture"/>
            <Property name="PlanetCloudTexture"/>
            <Property name="PlanetCloudMaskTexture"/>
            <Property name="PlanetNormalMapTexture"/>
            <Property name="PlanetWaterMaskTexture"/>
            <Property name="PlanetDayFile"/>
            <Property name="PlanetNightFile"/>
            <Property name="PlanetCloudFile"/>
            <Property name="PlanetCloudMaskFile"/>
            <Property name="PlanetNormalMapFile"/>
            <Property name="PlanetWaterMaskFile"/>
            <Property name="TileCacheSize"/>
            <Property name="TilesRead"/>
            <Property name="TilesResident"/>
            <Property name="NightLightGain"/>
            <Property name="TwilightWidth"/>
            <Property name="NormalMapStrength"/>
            <Property name="NormalMapGreenUp"/>
            <Property name="GlintColor"/>
            <Property name="GlintPower"/>
            <Property name="GlintFromDayAlpha"/>
            <Property name="CloudShadowStrength"/>
            <Property name="CloudHeight"/>
            <Property name="PlanetRadius"/>
            <Property name="Photometry"/>
            <Property name="SphericalTextureCoordinates"/>
            <Property name="SphericalLongitudeAtX"/>
            <Property name="DataLayer"/>
            <Property name="DataOpacity"/>
            <Property name="DataNanTransparent"/>
            <Property name="DataTransparentOutsideRange"/>
            <Property name="PackPlanetLayers"/>
            <Property name="PlanetAtmosphere"/>
            <Property name="AtmosphereModelRadius"/>
            <Property name="AtmosphereExposure"/>
            <Property name="AtmosphereScattering"/>
            <Property name="SkyShell"/>
            <Property name="Sun"/>
            <Property name="SunLongitude"/>
            <Property name="SunLatitude"/>
            <Property name="SunUTC"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Planet"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="StructuredGridRepresentation">
      <Documentation>Adds "Planet" to the representation types of structured data (a model grid from a reader, e.g. NetCDF).</Documentation>
      <RepresentationType subproxy="PlanetRepresentation" text="Planet"/>
      <SubProxy>
        <Proxy name="PlanetRepresentation" proxygroup="representations" proxyname="PlanetRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Planet">
            <Property name="PlanetDayTexture"/>
            <Property name="PlanetNightTexture"/>
            <Property name="PlanetCloudTexture"/>
            <Property name="PlanetCloudMaskTexture"/>
            <Property name="PlanetNormalMapTexture"/>
            <Property name="PlanetWaterMaskTexture"/>
            <Property name="PlanetDayFile"/>
            <Property name="PlanetNightFile"/>
            <Property name="PlanetCloudFile"/>
            <Property name="PlanetCloudMaskFile"/>
            <Property name="PlanetNormalMapFile"/>
            <Property name="PlanetWaterMaskFile"/>
            <Property name="TileCacheSize"/>
            <Property name="TilesRead"/>
            <Property name="TilesResident"/>
            <Property name="NightLightGain"/>
            <Property name="TwilightWidth"/>
            <Property name="NormalMapStrength"/>
            <Property name="NormalMapGreenUp"/>
            <Property name="GlintColor"/>
            <Property name="GlintPower"/>
            <Property name="GlintFromDayAlpha"/>
            <Property name="CloudShadowStrength"/>
            <Property name="CloudHeight"/>
            <Property name="PlanetRadius"/>
            <Property name="Photometry"/>
            <Property name="SphericalTextureCoordinates"/>
            <Property name="SphericalLongitudeAtX"/>
            <Property name="DataLayer"/>
            <Property name="DataOpacity"/>
            <Property name="DataNanTransparent"/>
            <Property name="DataTransparentOutsideRange"/>
            <Property name="PackPlanetLayers"/>
            <Property name="PlanetAtmosphere"/>
            <Property name="AtmosphereModelRadius"/>
            <Property name="AtmosphereExposure"/>
            <Property name="AtmosphereScattering"/>
            <Property name="SkyShell"/>
            <Property name="Sun"/>
            <Property name="SunLongitude"/>
            <Property name="SunLatitude"/>
            <Property name="SunUTC"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Planet"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
  <ProxyGroup name="misc">
    <Proxy name="SunEphemeris" class="vtkSunEphemeris">
      <Documentation>
        Where the sun stands over the Earth at a UTC instant (vtkSunEphemeris:
        the Astronomical Almanac's low-precision solar coordinates and the
        Greenwich mean sidereal time). Set UTC, then read SunDirection (the
        planet's model frame, for a directional scene light's position) or the
        subsolar point. Examples/paraview_planet.py --utc uses it.
      </Documentation>
      <StringVectorProperty name="UTC" command="SetUTC" number_of_elements="1"
                            default_values="2000-01-01T12:00:00Z">
        <Documentation>The instant, ISO 8601 in UTC: YYYY-MM-DDTHH:MM:SSZ.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TextureLongitudeOrigin" command="SetTextureLongitudeOrigin"
                            number_of_elements="1" default_values="-180">
        <Documentation>
          Longitude (degrees east) at texture u = 0; -180 for the bundled maps.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SunDirection" command="GetSunDirection" number_of_elements="3"
                            default_values="1 0 0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Unit vector to the sun in the planet's model frame.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SubsolarLatitude" command="GetSubsolarLatitude"
                            number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Latitude where the sun is overhead, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SubsolarLongitude" command="GetSubsolarLongitude"
                            number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Longitude (east) where the sun is overhead, degrees.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>

// PlanetViewer's scene: the planet (mesh, mapper, layers), its sun, its air,
// the camera, and what the keys change in them. The keys themselves and the
// legend are in ViewerKeys.
#ifndef ViewerScene_h
#define ViewerScene_h

#include "ViewerData.h"
#include "ViewerOptions.h"
#include "ViewerOverlays.h"

#include "vtkActor.h"
#include "vtkCornerAnnotation.h"
#include "vtkIcosphereSource.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetAtmosphereMapper.h"
#include "vtkPlanetMapper.h"
#include "vtkPlanetTileSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkSunEphemeris.h"
#include "vtkTangentSpaceFilter.h"
#include "vtkTexture.h"
#include "vtkTexturedSphereSource.h"

#include <memory>
#include <string>

namespace planetviewer
{
/// World direction of geographic LON,LAT on a planet turned by `rotation`.
void GeoDirection(double lon, double lat, double rotation, double out[3]);

/// The planet, its lights and the viewer's state.
class Viewer
{
public:
  explicit Viewer(const Options& o);

  /// The Earth's or Mars' air: its preset, the sky shell's actor, and on
  /// unless switched off (the Moon has none).
  void SetUpAtmosphere(const Options& o);

  void SetAtmosphere(bool on);

  void ToggleAtmosphere();

  /// With --data: the data layer and its scalar bar on or off.
  void ToggleData();

  /// The overlays (graticule, coastlines, borders) on or off.
  void ToggleOverlays();

  /// The planet's actor, and its overlays, turned to Rotation.
  void OrientPlanet();

  /// The uv sphere with frames, or a mesh without texture coordinates drawn
  /// with spherical ones (and the normal map on the sphere's own frame).
  void ConnectMesh(const Options& o);

  void LoadLayers();

  /// The layers given as files (--day FILE, ...): opened now, read as tiles;
  /// throws naming the option and what is wrong with the file.
  void LoadTiledLayers();

  void Reset();

  void PlaceSun();

  /// Moves the UTC instant (starting from now when there was none).
  void StepTime(double hours);

  /// Leaves the UTC instant for a sun moved by hand from where it was.
  void MoveSun(double dLon, double dLat);

  void ToggleGlint();

  void ToggleCloudShadows();

  void CyclePhotometry();

  void Toggle(int layer);

  void ApplyLayer(int layer);

  void Rotate(double deg);

  void UpdateLegend();

  /// Whether a layer is read from tiles (a file given on the command line).
  bool HasTiles() const;

  /// Renders until every tile the view asks for is shown (batch images).
  void RenderComplete();

  /// Renders and writes a PNG; false (and no file) when anything failed.
  bool WritePNG(const std::string& file);

  Options Opt;
  vtkNew<vtkTexturedSphereSource> Sphere;
  vtkNew<vtkTangentSpaceFilter> Frames;
  vtkNew<vtkSphereSource> LatLong;
  vtkNew<vtkIcosphereSource> Ico;
  vtkNew<vtkPlanetMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkLight> Sun;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkCornerAnnotation> Legend;
  std::unique_ptr<ViewerData> Data; // --data: the field and its scalar bar
  std::unique_ptr<ViewerOverlays> Overlays; // --graticule, --coastlines, --borders
  vtkNew<vtkPlanetAtmosphere> Air;
  vtkNew<vtkPlanetAtmosphereMapper> SkyMapper;
  vtkNew<vtkActor> Sky;
  bool HasAtmosphere = false;
  vtkSmartPointer<vtkTexture> Layers[vtkPlanetMapper::NUMBER_OF_LAYERS];
  // --day FILE and the like: the layer read as tiles (they win over Layers).
  vtkSmartPointer<vtkPlanetTileSource> Tiles[vtkPlanetMapper::NUMBER_OF_LAYERS];
  bool Enabled[vtkPlanetMapper::NUMBER_OF_LAYERS] = {};
  double Rotation = 0, SunLon = 0, SunLat = 0;
  vtkNew<vtkSunEphemeris> Clock;
  bool UseUtc = false;       // the sun from Clock's instant instead of SunLon, SunLat
  double CloudShadows = 0.0; // the strength 'c' turns on
  int Screenshots = 0;
};
} // namespace planetviewer

#endif

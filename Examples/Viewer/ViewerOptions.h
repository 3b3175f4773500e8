// PlanetViewer's command line: the options with their defaults, and the
// parser that checks each value (a message naming the option, never a guess).
#ifndef ViewerOptions_h
#define ViewerOptions_h

#include <iosfwd>
#include <string>

namespace planetviewer
{
/// The bodies PlanetViewer draws, by number (0, 1, 2).
extern const char* const kBodyNames[3];

struct Options
{
  int Body = 0;
  bool Offscreen = false;
  std::string Output;
  int Width = 800, Height = 600;
  // By default the planet is turned so that longitude 20 E is under the seed's
  // sun at (15,15,15), and seen from a little west of it: a gibbous planet.
  double CameraLon = -25, CameraLat = 20, CameraDistance = 4.4;
  bool LookAtPoint = false; // false: at the planet's centre
  double LookLon = 0, LookLat = 0, ViewAngle = 30;
  bool HasSun = false;
  double SunLon = 0, SunLat = 0;
  double Rotation = 45.0 - 180.0 - 20.0;
  double NightGain = 3.0;
  std::string Utc;     // empty: no UTC instant
  int Photometry = -1; // -1: the body's default
  double CloudShadows = 0.75, CloudHeight = 7.0;
  int Atmosphere = -1; // -1: the body's default (on for the Earth and Mars)
  double Exposure = 1.0;
  bool Precomputed = false; // --scattering precomputed: all orders, ozone, skylight
  std::string Textures;
  int Resolution = 256;
  std::string Mesh = "uv";
  // A field of a NetCDF file drawn as the data layer (empty: none).
  std::string DataFile, DataArray;
  bool HasDataRange = false;
  double DataRange[2] = { 0, 1 };
  std::string Colormap = "cool-warm";
  double DataOpacity = 1.0;
  int DataLayer = 0; // vtkPlanetMapper::DATA_BELOW_CLOUDS
  // Overlays: the graticule's spacing in degrees (0: none), GMT's coastlines
  // at a resolution (c, l, i, h, f; empty: none), national borders.
  double Graticule = 0.0;
  bool GraticuleLabels = false; // --labels: the graticule's degrees
  std::string Coastlines;
  bool Borders = false;
  bool LitLines = false; // --lit-lines: lit by the sun as the ground
  // Maps of any size read as tiles with GDAL, per vtkPlanetMapper layer
  // (--day, --night, --clouds, --cloud-mask, --normal, --water; empty: the
  // bundled texture), and each tiled layer's GPU cache in MiB.
  std::string LayerFiles[6];
  int TileCache = 256;
  // --hide clouds,night: layers that start switched off (as their keys do).
  bool Hidden[6] = {};
};

/// The option naming each layer's file ("--day", ...), in vtkPlanetMapper's layer order.
extern const char* const kLayerOptions[6];

/// The short usage text.
void Usage(std::ostream& os);

/// The options of the command line; throws std::runtime_error naming a bad
/// option or value; prints the usage and exits on --help.
Options Parse(int argc, char* argv[]);
} // namespace planetviewer

#endif

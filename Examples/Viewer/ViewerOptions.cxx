#include "ViewerOptions.h"

#include "ViewerErrors.h"

#include "vtkNew.h"
#include "vtkSunEphemeris.h"
#include <vtksys/CommandLineArguments.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#ifndef PLANETSHADING_TEXTURE_DIR
#define PLANETSHADING_TEXTURE_DIR ""
#endif

namespace planetviewer
{
const char* const kBodyNames[3] = { "Earth", "Moon", "Mars" };
const char* const kLayerOptions[6] = { "--day",        "--night",  "--clouds",
                                       "--cloud-mask", "--normal", "--water" };

void Usage(std::ostream& os)
{
  os << "Usage: PlanetViewer [0|1|2] [--offscreen] [--output FILE.png] [--size WxH]\n"
        "                    [--camera LON,LAT[,DIST]] [--look-at LON,LAT] [--view-angle DEG]\n"
        "                    [--sun LON,LAT] [--rotation DEG]\n"
        "                    [--utc YYYY-MM-DDTHH:MM:SSZ] [--photometry MODEL]\n"
        "                    [--cloud-shadows S] [--cloud-height KM]\n"
        "                    [--atmosphere on|off] [--exposure E] [--scattering single|precomputed]\n"
        "                    [--night-gain G] [--textures DIR] [--resolution N]\n"
        "                    [--mesh uv|sphere|ico]\n"
        "                    [--data FILE.nc --array NAME [--range LO,HI]\n"
        "                     [--colormap cool-warm|rainbow|grey] [--opacity A]\n"
        "                     [--data-layer below|above|multiply]]\n"
        "                    [--graticule DEG [--labels]] [--coastlines c|l|i|h|f] [--borders]\n"
        "                    [--lit-lines]\n"
        "                    [--day FILE] [--night FILE] [--clouds FILE] [--cloud-mask FILE]\n"
        "                    [--normal FILE] [--water FILE] [--tile-cache MIB]\n"
        "                    [--hide LAYER[,LAYER...]]  (day night clouds cloud-mask normal water)\n"
        "  0 Earth with day, night lights, clouds and cloud mask (default)\n"
        "  1 Moon, normal-mapped    2 Mars, normal-mapped (relief derived from albedo)\n"
        "  --day FILE ...: a layer from any global map GDAL reads (GeoTIFF, COG, JPEG 2000,\n"
        "  PDS, ISIS3, VRT, /vsicurl/URL), of any size, read as tiles\n"
        "  --lit-lines: the lines lit by the sun as the ground (else unlit); with the\n"
        "  atmosphere they are seen through the air either way\n";
}

std::vector<double> Numbers(const std::string& text, char sep, const std::string& option)
{
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep))
  {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
    {
      throw std::runtime_error(option + " expects numbers separated by '" + std::string(1, sep) +
                               "', got '" + text + "'");
    }
    values.push_back(v);
  }
  return values;
}

/// The texture folder: --textures, else the installed or the source-tree one.
std::string DefaultTextureDir(const char* argv0)
{
  if (const char* env = std::getenv("PLANETSHADING_TEXTURES"))
  {
    return env;
  }
  const std::string exeDir =
    vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::CollapseFullPath(argv0));
  const std::string installed = exeDir + "/../share/PlanetShading/textures";
  if (vtksys::SystemTools::FileIsDirectory(installed))
  {
    return installed;
  }
  return PLANETSHADING_TEXTURE_DIR;
}

/// Applies one option and its value to `o` (throws with a message naming the
/// option when the value is not one it takes).
void ApplyOption(Options& o, const std::string& a, const std::string& value)
{
  if (a == "--output")
  {
    o.Output = value;
  }
  else if (a == "--size")
  {
    const auto v = Numbers(value, 'x', "--size");
    if (v.size() != 2 || v[0] < 16 || v[1] < 16 || v[0] > 8192 || v[1] > 8192 ||
        v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
    {
      throw std::runtime_error("--size expects WxH with whole numbers from 16 to 8192");
    }
    o.Width = static_cast<int>(v[0]);
    o.Height = static_cast<int>(v[1]);
  }
  else if (a == "--camera")
  {
    const auto v = Numbers(value, ',', "--camera");
    if (v.size() < 2 || v.size() > 3 || (v.size() == 3 && v[2] <= 1.05))
    {
      throw std::runtime_error("--camera expects LON,LAT or LON,LAT,DIST with DIST > 1.05 radii");
    }
    o.CameraLon = v[0];
    o.CameraLat = v[1];
    if (v.size() == 3)
    {
      o.CameraDistance = v[2];
    }
  }
  else if (a == "--look-at")
  {
    const auto v = Numbers(value, ',', "--look-at");
    if (v.size() != 2)
    {
      throw std::runtime_error("--look-at expects LON,LAT");
    }
    o.LookAtPoint = true;
    o.LookLon = v[0];
    o.LookLat = v[1];
  }
  else if (a == "--view-angle")
  {
    o.ViewAngle = Numbers(value, ',', "--view-angle").at(0);
    if (o.ViewAngle < 0.1 || o.ViewAngle > 120)
    {
      throw std::runtime_error("--view-angle expects degrees from 0.1 to 120");
    }
  }
  else if (a == "--sun")
  {
    const auto v = Numbers(value, ',', "--sun");
    if (v.size() != 2)
    {
      throw std::runtime_error("--sun expects LON,LAT");
    }
    o.HasSun = true;
    o.SunLon = v[0];
    o.SunLat = v[1];
  }
  else if (a == "--utc")
  {
    o.Utc = value;
    vtkNew<vtkSunEphemeris> check;
    vtkNew<ErrorCatcher> error;
    check->AddObserver(vtkCommand::ErrorEvent, error);
    if (!check->SetUTC(o.Utc))
    {
      const std::size_t what = error->Message.find("Cannot read");
      std::string message = what == std::string::npos ? o.Utc : error->Message.substr(what);
      message.erase(message.find_last_not_of(" \n") + 1);
      throw std::runtime_error("--utc: " + message);
    }
  }
  else if (a == "--photometry")
  {
    const std::string model = value;
    const char* models[] = { "lambert", "lunar-lambert", "lommel-seeliger" };
    o.Photometry = static_cast<int>(std::find(models, models + 3, model) - models);
    if (o.Photometry == 3)
    {
      throw std::runtime_error("--photometry expects lambert, lunar-lambert or lommel-seeliger, "
                               "got '" +
                               model + "'");
    }
  }
  else if (a == "--cloud-shadows")
  {
    o.CloudShadows = Numbers(value, ',', "--cloud-shadows").at(0);
    if (o.CloudShadows < 0 || o.CloudShadows > 1)
    {
      throw std::runtime_error("--cloud-shadows expects a strength from 0 to 1");
    }
  }
  else if (a == "--cloud-height")
  {
    o.CloudHeight = Numbers(value, ',', "--cloud-height").at(0);
    if (o.CloudHeight < 0 || o.CloudHeight > 1000)
    {
      throw std::runtime_error("--cloud-height expects kilometres from 0 to 1000");
    }
  }
  else if (a == "--atmosphere")
  {
    const std::string onOff = value;
    if (onOff != "on" && onOff != "off")
    {
      throw std::runtime_error("--atmosphere expects on or off, got '" + onOff + "'");
    }
    o.Atmosphere = onOff == "on" ? 1 : 0;
  }
  else if (a == "--scattering")
  {
    if (value != std::string("single") && value != std::string("precomputed"))
    {
      throw std::runtime_error("--scattering expects single or precomputed, got '" +
                               std::string(value) + "'");
    }
    o.Precomputed = value == std::string("precomputed");
  }
  else if (a == "--exposure")
  {
    o.Exposure = Numbers(value, ',', "--exposure").at(0);
    if (o.Exposure <= 0 || o.Exposure > 1000)
    {
      throw std::runtime_error("--exposure expects a factor above 0 and up to 1000");
    }
  }
  else if (a == "--data")
  {
    o.DataFile = value;
    if (!vtksys::SystemTools::FileExists(o.DataFile, true))
    {
      throw std::runtime_error("--data: no file '" + o.DataFile + "'");
    }
  }
  else if (a == "--array")
  {
    o.DataArray = value;
  }
  else if (a == "--range")
  {
    const auto v = Numbers(value, ',', "--range");
    if (v.size() != 2 || !(v[0] < v[1]))
    {
      throw std::runtime_error("--range expects LO,HI with LO < HI");
    }
    o.HasDataRange = true;
    o.DataRange[0] = v[0];
    o.DataRange[1] = v[1];
  }
  else if (a == "--colormap")
  {
    o.Colormap = value;
    if (o.Colormap != "cool-warm" && o.Colormap != "rainbow" && o.Colormap != "grey")
    {
      throw std::runtime_error("--colormap expects cool-warm, rainbow or grey, got '" + o.Colormap +
                               "'");
    }
  }
  else if (a == "--opacity")
  {
    o.DataOpacity = Numbers(value, ',', "--opacity").at(0);
    if (o.DataOpacity < 0 || o.DataOpacity > 1)
    {
      throw std::runtime_error("--opacity expects a value from 0 to 1");
    }
  }
  else if (a == "--data-layer")
  {
    const std::string mode = value;
    const char* modes[] = { "below", "above", "multiply" }; // vtkPlanetMapper's order
    o.DataLayer = static_cast<int>(std::find(modes, modes + 3, mode) - modes);
    if (o.DataLayer == 3)
    {
      throw std::runtime_error("--data-layer expects below, above or multiply, got '" + mode + "'");
    }
  }
  else if (a == "--graticule")
  {
    o.Graticule = Numbers(value, ',', "--graticule").at(0);
    if (o.Graticule < 1 || o.Graticule > 90)
    {
      throw std::runtime_error("--graticule expects degrees between lines, from 1 to 90");
    }
  }
  else if (a == "--coastlines")
  {
    o.Coastlines = value;
    if (o.Coastlines.size() != 1 || std::string("clihf").find(o.Coastlines) == std::string::npos)
    {
      throw std::runtime_error("--coastlines expects a GSHHG resolution: c, l, i, h or f, got '" +
                               o.Coastlines + "'");
    }
  }
  else if (a == "--mesh")
  {
    o.Mesh = value;
    if (o.Mesh != "uv" && o.Mesh != "sphere" && o.Mesh != "ico")
    {
      throw std::runtime_error("--mesh expects uv, sphere or ico, got '" + o.Mesh + "'");
    }
  }
  else if (a == "--rotation")
  {
    o.Rotation = Numbers(value, ',', "--rotation").at(0);
  }
  else if (a == "--night-gain")
  {
    o.NightGain = Numbers(value, ',', "--night-gain").at(0);
    if (o.NightGain < 0)
    {
      throw std::runtime_error("--night-gain must not be negative");
    }
  }
  else if (a == "--hide")
  {
    std::stringstream names(value);
    for (std::string name; std::getline(names, name, ',');)
    {
      const std::string option = "--" + name;
      const auto* found = std::find(std::begin(kLayerOptions), std::end(kLayerOptions), option);
      if (found == std::end(kLayerOptions))
      {
        throw std::runtime_error("--hide expects layers among day, night, clouds, cloud-mask, "
                                 "normal, water; got '" + name + "'");
      }
      o.Hidden[found - kLayerOptions] = true;
    }
  }
  else if (a == "--tile-cache")
  {
    const double mib = Numbers(value, ',', "--tile-cache").at(0);
    if (mib < 4 || mib > 4096 || mib != std::floor(mib))
    {
      throw std::runtime_error("--tile-cache expects a whole number of MiB from 4 to 4096");
    }
    o.TileCache = static_cast<int>(mib);
  }
  else if (std::find(std::begin(kLayerOptions), std::end(kLayerOptions), a) != std::end(kLayerOptions))
  {
    if (value.empty())
    {
      throw std::runtime_error(a + " expects a file name");
    }
    o.LayerFiles[std::find(std::begin(kLayerOptions), std::end(kLayerOptions), a) - kLayerOptions] = value;
  }
  else if (a == "--textures")
  {
    o.Textures = value;
    if (!vtksys::SystemTools::FileIsDirectory(o.Textures))
    {
      throw std::runtime_error("--textures: '" + o.Textures + "' is not a folder");
    }
  }
  else if (a == "--resolution")
  {
    const double r = Numbers(value, ',', "--resolution").at(0);
    if (r < 8 || r > 4096 || r != std::floor(r))
    {
      throw std::runtime_error("--resolution expects a whole number from 8 to 4096");
    }
    o.Resolution = static_cast<int>(r);
  }
}

/// vtksys::CommandLineArguments' callback: the option through ApplyOption.
int OptionCallback(const char* argument, const char* value, void* options)
{
  ApplyOption(*static_cast<Options*>(options), argument, value ? value : "");
  return 1;
}

Options Parse(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0)
    {
      Usage(std::cout);
      std::exit(0);
    }
  }
  // vtksys walks the arguments; ApplyOption checks each value.
  vtksys::CommandLineArguments args;
  args.Initialize(argc, argv);
  args.StoreUnusedArguments(true);
  args.AddBooleanArgument("--offscreen", &o.Offscreen, "render without a window and exit");
  args.AddBooleanArgument("--borders", &o.Borders, "national borders (GMT)");
  args.AddBooleanArgument("--labels", &o.GraticuleLabels, "the graticule's labels");
  args.AddBooleanArgument("--lit-lines", &o.LitLines, "the lines lit by the sun");
  for (const char* option :
       { "--output", "--size", "--camera", "--look-at", "--view-angle", "--sun", "--utc",
         "--photometry", "--cloud-shadows", "--cloud-height", "--atmosphere", "--exposure", "--scattering",
         "--mesh", "--rotation", "--night-gain", "--textures", "--resolution", "--data", "--array",
         "--range", "--colormap", "--opacity", "--data-layer", "--graticule", "--coastlines",
         "--tile-cache", "--hide", "--day", "--night", "--clouds", "--cloud-mask", "--normal", "--water" })
  {
    args.AddCallback(option, vtksys::CommandLineArguments::SPACE_ARGUMENT, OptionCallback, &o,
                     "see --help");
  }
  if (!args.Parse())
  {
    throw std::runtime_error("an option is missing its value (see --help)");
  }
  // What is left: the planet's number (once), or an unknown argument.
  int count = 0;
  char** unused = nullptr;
  args.GetUnusedArguments(&count, &unused);
  bool bodySeen = false;
  for (int i = 1; i < count; ++i) // unused[0] is the program
  {
    const std::string a = unused[i];
    if (a != "0" && a != "1" && a != "2")
    {
      args.DeleteRemainingArguments(count, &unused);
      throw std::runtime_error("unknown argument '" + a + "'");
    }
    if (bodySeen)
    {
      args.DeleteRemainingArguments(count, &unused);
      throw std::runtime_error("more than one planet given ('" + a + "')");
    }
    o.Body = a[0] - '0';
    bodySeen = true;
  }
  args.DeleteRemainingArguments(count, &unused);
  if (o.GraticuleLabels && o.Graticule <= 0)
  {
    throw std::runtime_error("--labels needs --graticule DEG");
  }
  if (o.LitLines && o.Graticule <= 0 && o.Coastlines.empty() && !o.Borders)
  {
    throw std::runtime_error("--lit-lines needs --graticule, --coastlines or --borders");
  }
  if (o.Offscreen && o.Output.empty())
  {
    throw std::runtime_error("--offscreen needs --output FILE.png");
  }
  if (!o.Output.empty() &&
      vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(o.Output)) !=
        ".png")
  {
    throw std::runtime_error("--output must name a .png file");
  }
  if (o.DataFile.empty() != o.DataArray.empty())
  {
    throw std::runtime_error(o.DataFile.empty() ? "--array needs --data FILE.nc"
                                                : "--data needs --array NAME");
  }
  if (o.Textures.empty())
  {
    o.Textures = DefaultTextureDir(argv[0]);
  }
  return o;
}
} // namespace planetviewer

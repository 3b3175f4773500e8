// PlanetViewer: the Earth with four layers, or the Moon or Mars normal-mapped,
// in an interactive window or rendered to a PNG file.
//
//   PlanetViewer [0|1|2] [options]      0 Earth (default), 1 Moon, 2 Mars
//
// Options (batch mode for scripts and docs):
//   --offscreen            render without a window and exit (needs --output)
//   --output FILE.png      write the rendered image
//   --size WxH             image size (default 800x600)
//   --camera LON,LAT[,D]   camera above geographic LON,LAT degrees, D radii away
//   --look-at LON,LAT      look at the ground point LON,LAT instead of the centre
//   --view-angle DEG       the camera's view angle (default 30)
//   --sun LON,LAT          sun above LON,LAT (default: the seed's (15,15,15))
//   --rotation DEG         turn the planet about its axis (default -155: 20 E faces
//                          the seed's sun)
//   --utc YYYY-MM-DDTHH:MM:SSZ  the sun where it stood over the Earth at that
//                          UTC instant (a directional sun; replaces --sun)
//   --photometry MODEL     lambert, lunar-lambert or lommel-seeliger (default:
//                          lambert for the Earth, lunar-lambert for the Moon and Mars)
//   --cloud-shadows S      strength of the Earth's cloud shadows, 0 to 1 (default
//                          0.75, as Celestia; 0 turns them off)
//   --cloud-height KM      height of the cloud shell (default 7 km)
//   --atmosphere on|off    the air: sky shell and aerial perspective (default on
//                          for the Earth and Mars, which has no preset for the Moon)
//   --exposure E           the atmosphere's exposure (default 1)
//   --night-gain G         brightness of the city lights (default 3)
//   --textures DIR         folder with the texture files (see CREDITS.md)
//   --resolution N         sphere with 2N x N quads (default 256)
//   --mesh uv|sphere|ico   the planet's mesh: vtkTexturedSphereSource with its
//                          texture coordinates and vtkTangentSpaceFilter frames
//                          (default), or vtkSphereSource or vtkIcosphereSource
//                          without texture coordinates, drawn with spherical
//                          ones computed per fragment
//   --help
//
// Keys in the window are listed in its legend ('h' hides it).
#include "vtkHeightMapToNormalMap.h"
#include "vtkIcosphereSource.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetAtmosphereMapper.h"
#include "vtkPlanetMapper.h"
#include "vtkSunEphemeris.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCornerAnnotation.h"
#include "vtkExecutive.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkImageResize.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTexturedSphereSource.h"
#include "vtkWindowToImageFilter.h"
#include <vtksys/CommandLineArguments.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef PLANETSHADING_TEXTURE_DIR
#define PLANETSHADING_TEXTURE_DIR ""
#endif

namespace
{
const char* const kBodyNames[3] = { "Earth", "Moon", "Mars" };

/// Collects VTK errors (a reader's complaint about a truncated file).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    Message += data ? static_cast<const char*>(data) : "error";
  }
  std::string Message;
};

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
  std::string Textures;
  int Resolution = 256;
  std::string Mesh = "uv";
};

void Usage(std::ostream& os)
{
  os << "Usage: PlanetViewer [0|1|2] [--offscreen] [--output FILE.png] [--size WxH]\n"
        "                    [--camera LON,LAT[,DIST]] [--look-at LON,LAT] [--view-angle DEG]\n"
        "                    [--sun LON,LAT] [--rotation DEG]\n"
        "                    [--utc YYYY-MM-DDTHH:MM:SSZ] [--photometry MODEL]\n"
        "                    [--cloud-shadows S] [--cloud-height KM]\n"
        "                    [--atmosphere on|off] [--exposure E]\n"
        "                    [--night-gain G] [--textures DIR] [--resolution N]\n"
        "                    [--mesh uv|sphere|ico]\n"
        "  0 Earth with day, night lights, clouds and cloud mask (default)\n"
        "  1 Moon, normal-mapped    2 Mars, normal-mapped (relief derived from albedo)\n";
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
  else if (a == "--exposure")
  {
    o.Exposure = Numbers(value, ',', "--exposure").at(0);
    if (o.Exposure <= 0 || o.Exposure > 1000)
    {
      throw std::runtime_error("--exposure expects a factor above 0 and up to 1000");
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
  for (const char* option :
       { "--output", "--size", "--camera", "--look-at", "--view-angle", "--sun", "--utc",
         "--photometry", "--cloud-shadows", "--cloud-height", "--atmosphere", "--exposure",
         "--mesh", "--rotation", "--night-gain", "--textures", "--resolution" })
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
  if (o.Textures.empty())
  {
    o.Textures = DefaultTextureDir(argv[0]);
  }
  return o;
}

/// libjpeg reads a truncated JPEG without an error (it pads the image grey),
/// so look for the end-of-image marker near the end of a JPEG file ourselves.
/// Files that are not JPEG (by their first bytes) pass.
bool JPEGLooksComplete(const std::string& file)
{
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f)
  {
    return false;
  }
  unsigned char magic[2] = { 0, 0 };
  if (std::fread(magic, 1, 2, f) != 2 || magic[0] != 0xFF || magic[1] != 0xD8)
  {
    std::fclose(f);
    return true;
  }
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  const long tail = std::min<long>(size, 4096);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(tail));
  std::fseek(f, size - tail, SEEK_SET);
  const std::size_t got = std::fread(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  for (std::size_t i = 0; i + 1 < got; ++i)
  {
    if (bytes[i] == 0xFF && bytes[i + 1] == 0xD9)
    {
      return true;
    }
  }
  return false;
}

/// Reads an image or throws with the file name and what was expected.
vtkSmartPointer<vtkImageData> ReadTexture(const std::string& dir, const std::string& name,
                                          const std::string& what)
{
  const std::string file = dir + "/" + name;
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    throw std::runtime_error("missing texture " + file + " (" + what + ")");
  }
  vtkSmartPointer<vtkImageReader2> reader = vtkSmartPointer<vtkImageReader2>::Take(
    vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    throw std::runtime_error("cannot read texture " + file + ": not a PNG or JPEG image (" + what +
                             ")");
  }
  if (!JPEGLooksComplete(file))
  {
    throw std::runtime_error("cannot read texture " + file + " (" + what +
                             "): truncated JPEG, no end-of-image marker");
  }
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (!errors->Message.empty() || dims[0] < 2 || dims[1] < 2 ||
      !image->GetPointData()->GetScalars())
  {
    throw std::runtime_error(
      "cannot read texture " + file + " (" + what +
      "): " + (errors->Message.empty() ? std::string("no image data") : errors->Message));
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  return copy;
}

/// An RGB image with a grey image as its alpha (scaled to its size).
vtkSmartPointer<vtkImageData> WithAlpha(vtkImageData* rgb, vtkImageData* grey)
{
  vtkNew<vtkImageResize> fit;
  fit->SetInputData(grey);
  fit->SetOutputDimensions(rgb->GetDimensions());
  vtkNew<vtkImageExtractComponents> first; // the mask's first channel
  first->SetInputConnection(fit->GetOutputPort());
  first->SetComponents(0);
  vtkNew<vtkImageExtractComponents> colour; // RGB of the colour image
  colour->SetInputData(rgb);
  colour->SetComponents(0, 1, 2);
  vtkNew<vtkImageAppendComponents> rgba;
  rgba->AddInputConnection(colour->GetOutputPort());
  rgba->AddInputConnection(first->GetOutputPort());
  rgba->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(rgba->GetOutput());
  return image;
}

vtkSmartPointer<vtkTexture> MakeTexture(vtkImageData* image)
{
  auto t = vtkSmartPointer<vtkTexture>::New();
  t->SetInputData(image);
  return t;
}

/// World direction of geographic LON,LAT on a planet turned by `rotation`.
void GeoDirection(double lon, double lat, double rotation, double out[3])
{
  const double l = (lon + 180.0 + rotation) * M_PI / 180.0, b = lat * M_PI / 180.0;
  out[0] = std::cos(b) * std::cos(l);
  out[1] = std::cos(b) * std::sin(l);
  out[2] = std::sin(b);
}

/// The planet, its lights and the viewer's state.
class Viewer
{
public:
  explicit Viewer(const Options& o)
    : Opt(o)
  {
    Sphere->SetRadius(1.0);
    Sphere->SetThetaResolution(2 * o.Resolution);
    Sphere->SetPhiResolution(o.Resolution);
    Frames->SetInputConnection(Sphere->GetOutputPort());
    ConnectMesh(o);
    Mapper->SetNightLightGain(o.NightGain);
    Mapper->SetCloudHeight(o.CloudHeight);
    Mapper->SetPlanetRadius(6371.0);
    CloudShadows = o.Body == 0 ? o.CloudShadows : 0.0;
    Mapper->SetCloudShadowStrength(CloudShadows);
    // The Moon and Mars are not Lambertian: their full disc is bright to the limb.
    Mapper->SetPhotometry(o.Photometry >= 0 ? o.Photometry
                            : o.Body == 0   ? vtkPlanetMapper::LAMBERT
                                            : vtkPlanetMapper::LUNAR_LAMBERT);
    Actor->SetMapper(Mapper);
    SetUpAtmosphere(o);
    vtkProperty* p = Actor->GetProperty();
    p->SetColor(1, 1, 1); // the seed's white material
    p->SetAmbient(0.0);
    p->SetDiffuse(1.0);
    p->SetSpecular(0.0); // the Earth's specular is the ocean glint, on water only
    p->SetSpecularPower(30);
    LoadLayers();
    Sun->SetLightTypeToSceneLight();
    Sun->SetPositional(true);
    Sun->SetConeAngle(180);
    Sun->SetColor(1, 1, 1);
    Renderer->AddLight(Sun);
    Renderer->AddActor(Actor);
    Renderer->SetBackground(0, 0, 0);
    Legend->GetTextProperty()->SetFontSize(14);
    Legend->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
    Renderer->AddViewProp(Legend);
    Window->AddRenderer(Renderer);
    Window->SetSize(o.Width, o.Height);
    Window->SetMultiSamples(0);
    Window->SetWindowName((std::string("PlanetViewer - ") + kBodyNames[o.Body]).c_str());
    Reset();
  }

  /// The Earth's or Mars' air: its preset, the sky shell's actor, and on
  /// unless switched off (the Moon has none).
  void SetUpAtmosphere(const Options& o)
  {
    HasAtmosphere = o.Body != 1;
    if (o.Body == 2)
    {
      Air->SetMarsPreset();
    }
    Air->SetExposure(o.Exposure);
    SkyMapper->SetAtmosphere(Air);
    Sky->SetMapper(SkyMapper);
    Sky->PickableOff();
    Renderer->AddActor(Sky);
    SetAtmosphere(HasAtmosphere && o.Atmosphere != 0);
    if (o.Body == 1 && o.Atmosphere == 1)
    {
      std::cerr << "Note: the Moon has no atmosphere; --atmosphere on is ignored.\n";
    }
  }

  void SetAtmosphere(bool on)
  {
    Mapper->SetAtmosphere(on ? Air.Get() : nullptr);
    Sky->SetVisibility(on);
  }

  void ToggleAtmosphere()
  {
    if (HasAtmosphere)
    {
      SetAtmosphere(Mapper->GetAtmosphere() == nullptr);
      UpdateLegend();
    }
  }

  /// The uv sphere with frames, or a mesh without texture coordinates drawn
  /// with spherical ones (and the normal map on the sphere's own frame).
  void ConnectMesh(const Options& o)
  {
    if (o.Mesh == "uv")
    {
      Mapper->SetInputConnection(Frames->GetOutputPort());
      return;
    }
    Mapper->SetSphericalTextureCoordinates(true);
    if (o.Mesh == "sphere")
    {
      LatLong->SetRadius(1.0);
      LatLong->SetThetaResolution(2 * o.Resolution);
      LatLong->SetPhiResolution(o.Resolution);
      Mapper->SetInputConnection(LatLong->GetOutputPort());
    }
    else
    {
      // About as many triangles as the uv sphere of this resolution.
      const int subdivisions = static_cast<int>(
        std::lround(std::log(4.0 * o.Resolution * o.Resolution / 20.0) / std::log(4.0)));
      Ico->SetSubdivisions(std::max(1, std::min(8, subdivisions)));
      Mapper->SetInputConnection(Ico->GetOutputPort());
    }
  }

  void LoadLayers()
  {
    const std::string& d = Opt.Textures;
    if (Opt.Body == 0)
    {
      auto clouds = ReadTexture(d, "earth_clouds.jpg", "Earth cloud colour and density, grey");
      // The water mask for the ocean glint rides in the day texture's alpha:
      // no extra texture read.
      auto day = ReadTexture(d, "earth_day.jpg", "Earth day colour");
      auto water = ReadTexture(d, "earth_water.png", "Earth water mask, from GSHHG");
      Layers[vtkPlanetMapper::DAY] = MakeTexture(WithAlpha(day, water));
      Mapper->SetGlintFromDayAlpha(true);
      Layers[vtkPlanetMapper::NIGHT] =
        MakeTexture(ReadTexture(d, "earth_night.jpg", "Earth city lights"));
      Layers[vtkPlanetMapper::CLOUDS] = MakeTexture(clouds);
      Layers[vtkPlanetMapper::CLOUD_MASK] = MakeTexture(clouds);
    }
    else if (Opt.Body == 1)
    {
      Layers[vtkPlanetMapper::DAY] = MakeTexture(ReadTexture(d, "moon_color.jpg", "Moon colour"));
      Layers[vtkPlanetMapper::NORMAL_MAP] =
        MakeTexture(ReadTexture(d, "moon_normal.png", "Moon tangent-space normal map"));
      // Stellarium's map stores green pointing down the image (DirectX style).
      Mapper->SetNormalMapGreenUp(false);
    }
    else
    {
      auto colour = ReadTexture(d, "mars_color.jpg", "Mars colour");
      Layers[vtkPlanetMapper::DAY] = MakeTexture(colour);
      // No packaged Mars normal map: relief from the albedo as a height proxy.
      vtkNew<vtkHeightMapToNormalMap> relief;
      relief->SetInputData(colour);
      relief->SetHeightScale(0.004);
      relief->Update();
      auto normals = vtkSmartPointer<vtkImageData>::New();
      normals->ShallowCopy(relief->GetOutput());
      Layers[vtkPlanetMapper::NORMAL_MAP] = MakeTexture(normals);
    }
    for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
    {
      Enabled[l] = Layers[l] != nullptr;
      vtkPlanetMapper::SetLayerTexture(Actor->GetProperty(), l, Layers[l]);
    }
  }

  void Reset()
  {
    Rotation = Opt.Rotation;
    UseUtc = !Opt.Utc.empty();
    if (UseUtc)
    {
      Clock->SetUTC(Opt.Utc);
    }
    if (Opt.HasSun)
    {
      SunLon = Opt.SunLon;
      SunLat = Opt.SunLat;
    }
    else
    {
      // The seed's sun at (15,15,15), in the planet's geographic frame.
      SunLon = 45.0 - 180.0 - Rotation;
      SunLat = std::asin(1.0 / std::sqrt(3.0)) * 180.0 / M_PI;
    }
    Actor->SetOrientation(0, 0, Rotation);
    double d[3];
    GeoDirection(Opt.CameraLon, Opt.CameraLat, Rotation, d);
    vtkCamera* cam = Renderer->GetActiveCamera();
    double focal[3] = { 0, 0, 0 };
    if (Opt.LookAtPoint)
    {
      GeoDirection(Opt.LookLon, Opt.LookLat, Rotation, focal);
    }
    cam->SetFocalPoint(focal);
    cam->SetPosition(Opt.CameraDistance * d[0], Opt.CameraDistance * d[1],
                     Opt.CameraDistance * d[2]);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(Opt.ViewAngle);
    PlaceSun();
  }

  void PlaceSun()
  {
    if (UseUtc)
    {
      // The sun of the instant: directional, following the planet's rotation.
      Actor->SetOrientation(0, 0, Rotation);
      Clock->ApplyToLight(Sun, Actor);
      SunLon = Clock->GetSubsolarLongitude();
      SunLat = Clock->GetSubsolarLatitude();
    }
    else
    {
      double d[3];
      GeoDirection(SunLon, SunLat, Rotation, d);
      const double distance = std::sqrt(3.0) * 15.0;
      Sun->SetPositional(true);
      Sun->SetPosition(distance * d[0], distance * d[1], distance * d[2]);
      Sun->SetFocalPoint(0, 0, 0);
    }
    Renderer->ResetCameraClippingRange();
    UpdateLegend();
  }

  /// Moves the UTC instant (starting from now when there was none).
  void StepTime(double hours)
  {
    if (!UseUtc)
    {
      Clock->SetJulianDate(vtkSunEphemeris::ToJulianDate(1970, 1, 1, 0, 0, 0.0) +
                           static_cast<double>(std::time(nullptr)) / 86400.0);
      UseUtc = true;
      hours = 0.0;
    }
    Clock->AddHours(hours);
    PlaceSun();
  }

  /// Leaves the UTC instant for a sun moved by hand from where it was.
  void MoveSun(double dLon, double dLat)
  {
    UseUtc = false;
    SunLon += dLon;
    SunLat = std::max(-89.0, std::min(89.0, SunLat + dLat));
    PlaceSun();
  }

  void ToggleGlint()
  {
    Mapper->SetGlintFromDayAlpha(!Mapper->GetGlintFromDayAlpha());
    UpdateLegend();
  }

  void ToggleCloudShadows()
  {
    const bool on = Mapper->GetCloudShadowStrength() == 0.0;
    Mapper->SetCloudShadowStrength(on ? (CloudShadows > 0 ? CloudShadows : 0.75) : 0.0);
    UpdateLegend();
  }

  void CyclePhotometry()
  {
    Mapper->SetPhotometry((Mapper->GetPhotometry() + 1) % 3);
    UpdateLegend();
  }

  void Toggle(int layer)
  {
    if (!Layers[layer])
    {
      return;
    }
    Enabled[layer] = !Enabled[layer];
    ApplyLayer(layer);
    if (layer == vtkPlanetMapper::CLOUDS)
    {
      ApplyLayer(vtkPlanetMapper::CLOUD_MASK); // a mask means nothing without clouds
    }
    UpdateLegend();
  }

  void ApplyLayer(int layer)
  {
    bool on = Enabled[layer];
    if (layer == vtkPlanetMapper::CLOUD_MASK)
    {
      on = on && Enabled[vtkPlanetMapper::CLOUDS];
    }
    vtkPlanetMapper::SetLayerTexture(Actor->GetProperty(), layer,
                                     on ? Layers[layer].Get() : nullptr);
  }

  void Rotate(double deg)
  {
    Rotation += deg;
    if (!UseUtc)
    {
      SunLon -= deg; // the sun stays where it is in the sky
    }
    Actor->SetOrientation(0, 0, Rotation);
    PlaceSun();
  }

  void UpdateLegend()
  {
    const char* names[] = { "day",        "night lights", "clouds",
                            "cloud mask", "normal map",   "water mask" };
    std::ostringstream s;
    s << kBodyNames[Opt.Body] << "\n";
    for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
    {
      if (Layers[l])
      {
        s << (l + 1) << "  " << names[l] << (Enabled[l] ? "  on" : "  off") << "\n";
      }
    }
    const char* photometry[] = { "Lambert", "Lunar-Lambert", "Lommel-Seeliger" };
    s << "arrows  move the sun (lon " << std::lround(SunLon) << ", lat " << std::lround(SunLat)
      << ")\n, .  time -/+ 1 hour    < >  -/+ 1 day\n"
      << (UseUtc ? "   UTC " + Clock->GetUTCString() : std::string("   (no UTC instant)"))
      << "\np  photometry: " << photometry[Mapper->GetPhotometry()];
    if (HasAtmosphere)
    {
      s << "\na  atmosphere" << (Mapper->GetAtmosphere() ? "  on" : "  off");
    }
    if (Layers[vtkPlanetMapper::CLOUDS])
    {
      s << "\nc  cloud shadows" << (Mapper->GetCloudShadowStrength() > 0 ? "  on" : "  off");
      s << "\ng  ocean glint" << (Mapper->GetGlintFromDayAlpha() ? "  on" : "  off");
    }
    s << "\n[ ]  rotate the planet\no  reset    k  screenshot\nh  hide this legend    q  quit";
    Legend->SetText(vtkCornerAnnotation::UpperLeft, s.str().c_str());
  }

  /// Renders and writes a PNG; false (and no file) when anything failed.
  bool WritePNG(const std::string& file)
  {
    Window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    int dims[3];
    grab->GetOutput()->GetDimensions(dims);
    if (dims[0] < 1 || dims[1] < 1)
    {
      std::cerr << "PlanetViewer: nothing was rendered, no image written\n";
      return false;
    }
    // Write next to the target, then rename: never a half-written file.
    const std::string partial = file + ".partial";
    vtkNew<vtkPNGWriter> writer;
    vtkNew<ErrorCatcher> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(partial.c_str());
    writer->Write();
    if (!errors->Message.empty() || writer->GetErrorCode() != 0 ||
        std::rename(partial.c_str(), file.c_str()) != 0)
    {
      vtksys::SystemTools::RemoveFile(partial);
      std::cerr << "PlanetViewer: could not write " << file << "\n";
      return false;
    }
    std::cout << "wrote " << file << " (" << dims[0] << "x" << dims[1] << ")\n";
    return true;
  }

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
  vtkNew<vtkPlanetAtmosphere> Air;
  vtkNew<vtkPlanetAtmosphereMapper> SkyMapper;
  vtkNew<vtkActor> Sky;
  bool HasAtmosphere = false;
  vtkSmartPointer<vtkTexture> Layers[vtkPlanetMapper::NUMBER_OF_LAYERS];
  bool Enabled[vtkPlanetMapper::NUMBER_OF_LAYERS] = {};
  double Rotation = 0, SunLon = 0, SunLat = 0;
  vtkNew<vtkSunEphemeris> Clock;
  bool UseUtc = false;       // the sun from Clock's instant instead of SunLon, SunLat
  double CloudShadows = 0.0; // the strength 'c' turns on
  int Screenshots = 0;
};

/// Trackball camera plus the viewer's keys.
class ViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  Viewer* Target = nullptr;

  void OnKeyPress() override
  {
    const std::string key = this->Interactor->GetKeySym() ? this->Interactor->GetKeySym() : "";
    bool handled = true;
    if (key == "Left" || key == "Right")
    {
      Target->MoveSun(key == "Left" ? -10 : 10, 0);
    }
    else if (key == "Up" || key == "Down")
    {
      Target->MoveSun(0, key == "Up" ? 10 : -10);
    }
    else
    {
      handled = false;
    }
    if (handled)
    {
      this->Interactor->Render();
      return;
    }
    this->Superclass::OnKeyPress();
  }

  void OnChar() override
  {
    const char c = this->Interactor->GetKeyCode();
    switch (c)
    {
      case '1':
      case '2':
      case '3':
      case '4':
      case '5':
        Target->Toggle(c - '1');
        break;
      case '[':
      case ']':
        Target->Rotate(c == '[' ? -10 : 10);
        break;
      case ',':
      case '.':
        Target->StepTime(c == ',' ? -1 : 1);
        break;
      case '<':
      case '>':
        Target->StepTime(c == '<' ? -24 : 24);
        break;
      case 'p':
        Target->CyclePhotometry();
        break;
      case 'a':
        Target->ToggleAtmosphere();
        break;
      case 'c':
        Target->ToggleCloudShadows();
        break;
      case 'g':
        Target->ToggleGlint();
        break;
      case 'o':
        Target->Reset();
        break;
      case 'h':
        Target->Legend->SetVisibility(!Target->Legend->GetVisibility());
        break;
      case 'k':
        Target->WritePNG("planet-screenshot-" + std::to_string(++Target->Screenshots) + ".png");
        break;
      case 'q':
      case 'e':
        this->Superclass::OnChar(); // VTK's quit keys
        return;
      default:
        return; // VTK's other keys (wireframe, pick, stereo) would spoil the planet
    }
    this->Interactor->Render();
  }
};
vtkStandardNewMacro(ViewerStyle);
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  try
  {
    options = Parse(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "PlanetViewer: " << e.what() << "\n";
    Usage(std::cerr);
    return 2;
  }
  try
  {
    Viewer viewer(options);
    if (options.Offscreen)
    {
      viewer.Legend->SetVisibility(false);
      viewer.Window->SetOffScreenRendering(1);
      return viewer.WritePNG(options.Output) ? 0 : 1;
    }
    vtkNew<vtkRenderWindowInteractor> interactor;
    vtkNew<ViewerStyle> style;
    style->Target = &viewer;
    interactor->SetInteractorStyle(style);
    interactor->SetRenderWindow(viewer.Window);
    viewer.Window->Render();
    if (!options.Output.empty() && !viewer.WritePNG(options.Output))
    {
      return 1;
    }
    interactor->Start();
  }
  catch (const std::exception& e)
  {
    std::cerr << "PlanetViewer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

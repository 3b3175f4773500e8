#include "ViewerScene.h"

#include "ViewerErrors.h"
#include "ViewerTextures.h"

#include "vtkCamera.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkPNGWriter.h"
#include "vtkProperty.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace planetviewer
{
/// World direction of geographic LON,LAT on a planet turned by `rotation`.
void GeoDirection(double lon, double lat, double rotation, double out[3])
{
  const double l = (lon + 180.0 + rotation) * M_PI / 180.0, b = lat * M_PI / 180.0;
  out[0] = std::cos(b) * std::cos(l);
  out[1] = std::cos(b) * std::sin(l);
  out[2] = std::sin(b);
}

//------------------------------------------------------------------------------
Viewer::Viewer(const Options& o)
  : Opt(o)
{
  Sphere->SetRadius(1.0);
  Sphere->SetThetaResolution(2 * o.Resolution);
  Sphere->SetPhiResolution(o.Resolution);
  Frames->SetInputConnection(Sphere->GetOutputPort());
  ConnectMesh(o);
  if (!o.DataFile.empty())
  {
    Data.reset(new ViewerData(o));
    Data->ApplyTo(Mapper); // the model grid is the planet's mesh
    Renderer->AddViewProp(Data->GetScalarBar());
    std::cout << "data: " << Data->Describe() << "\n";
  }
  else
  {
    Mapper->ScalarVisibilityOff(); // the meshes' own arrays are no data layer
  }
  Overlays.reset(new ViewerOverlays(o));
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
  Overlays->AddTo(Renderer); // after the planet, as planet_viewer.py draws them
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

//------------------------------------------------------------------------------
void Viewer::SetUpAtmosphere(const Options& o)
{
  HasAtmosphere = o.Body != 1;
  if (o.Body == 2)
  {
    Air->SetMarsPreset();
  }
  Air->SetExposure(o.Exposure);
  Air->SetScatteringModel(o.Precomputed ? vtkPlanetAtmosphere::PRECOMPUTED
                                        : vtkPlanetAtmosphere::SINGLE_SCATTERING);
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

//------------------------------------------------------------------------------
void Viewer::SetAtmosphere(bool on)
{
  Mapper->SetAtmosphere(on ? Air.Get() : nullptr);
  Sky->SetVisibility(on);
  Overlays->SetAtmosphere(on ? Air.Get() : nullptr);
}

//------------------------------------------------------------------------------
void Viewer::ToggleAtmosphere()
{
  if (HasAtmosphere)
  {
    SetAtmosphere(Mapper->GetAtmosphere() == nullptr);
    UpdateLegend();
  }
}

//------------------------------------------------------------------------------
void Viewer::OrientPlanet()
{
  Actor->SetOrientation(0, 0, Rotation);
  if (Overlays)
  {
    Overlays->SetRotation(Rotation);
  }
}

void Viewer::ToggleOverlays()
{
  if (!Overlays->Empty())
  {
    Overlays->SetVisibility(!Overlays->GetVisibility());
    UpdateLegend();
  }
}

//------------------------------------------------------------------------------
void Viewer::ToggleData()
{
  if (Data)
  {
    Mapper->SetScalarVisibility(!Mapper->GetScalarVisibility());
    Data->GetScalarBar()->SetVisibility(Mapper->GetScalarVisibility());
    UpdateLegend();
  }
}

//------------------------------------------------------------------------------
void Viewer::ConnectMesh(const Options& o)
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

//------------------------------------------------------------------------------
void Viewer::LoadLayers()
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
  LoadTiledLayers();
  for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
  {
    Enabled[l] = (Layers[l] != nullptr || Tiles[l] != nullptr) && !Opt.Hidden[l];
  }
  for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
  {
    ApplyLayer(l);
  }
}

//------------------------------------------------------------------------------
void Viewer::LoadTiledLayers()
{
  for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
  {
    if (Opt.LayerFiles[l].empty())
    {
      continue;
    }
    auto tiles = vtkSmartPointer<vtkPlanetTileSource>::New();
    tiles->SetFileName(Opt.LayerFiles[l].c_str());
    std::string error;
    if (!tiles->Initialize(error))
    {
      throw std::runtime_error(std::string(kLayerOptions[l]) + ": " + error);
    }
    Tiles[l] = tiles;
  }
  Mapper->SetTileCacheSize(Opt.TileCache);
  if (Opt.Body == 0 && Tiles[vtkPlanetMapper::DAY] && Layers[vtkPlanetMapper::DAY])
  {
    // The bundled day image carried the water mask in its alpha: a tiled day
    // colour takes the mask as a layer of its own (unless --water gave one).
    vtkImageData* withWater = Layers[vtkPlanetMapper::DAY]->GetInput();
    vtkNew<vtkImageExtractComponents> water;
    water->SetInputData(withWater);
    water->SetComponents(3);
    water->Update();
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->ShallowCopy(water->GetOutput());
    Layers[vtkPlanetMapper::SPECULAR_MASK] = MakeTexture(mask);
    Mapper->SetGlintFromDayAlpha(false);
  }
}

//------------------------------------------------------------------------------
bool Viewer::HasTiles() const
{
  return std::any_of(std::begin(Tiles), std::end(Tiles),
                     [](const vtkSmartPointer<vtkPlanetTileSource>& t) { return t != nullptr; });
}

void Viewer::RenderComplete()
{
  Window->Render();
  // Each render asks for the tiles it shows; the loaders read them meanwhile.
  for (int renders = 1; HasTiles() && !Mapper->GetTilesComplete() && renders < 1000; ++renders)
  {
    Mapper->WaitForTiles();
    Window->Render();
  }
}

//------------------------------------------------------------------------------
void Viewer::Reset()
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
  OrientPlanet();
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

//------------------------------------------------------------------------------
void Viewer::PlaceSun()
{
  if (UseUtc)
  {
    // The sun of the instant: directional, following the planet's rotation.
    OrientPlanet();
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

//------------------------------------------------------------------------------
void Viewer::StepTime(double hours)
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

//------------------------------------------------------------------------------
void Viewer::MoveSun(double dLon, double dLat)
{
  UseUtc = false;
  SunLon += dLon;
  SunLat = std::max(-89.0, std::min(89.0, SunLat + dLat));
  PlaceSun();
}

//------------------------------------------------------------------------------
void Viewer::ToggleGlint()
{
  Mapper->SetGlintFromDayAlpha(!Mapper->GetGlintFromDayAlpha());
  UpdateLegend();
}

//------------------------------------------------------------------------------
void Viewer::ToggleCloudShadows()
{
  const bool on = Mapper->GetCloudShadowStrength() == 0.0;
  Mapper->SetCloudShadowStrength(on ? (CloudShadows > 0 ? CloudShadows : 0.75) : 0.0);
  UpdateLegend();
}

//------------------------------------------------------------------------------
void Viewer::CyclePhotometry()
{
  Mapper->SetPhotometry((Mapper->GetPhotometry() + 1) % 3);
  UpdateLegend();
}

//------------------------------------------------------------------------------
void Viewer::Toggle(int layer)
{
  if (!Layers[layer] && !Tiles[layer])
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

//------------------------------------------------------------------------------
void Viewer::ApplyLayer(int layer)
{
  bool on = Enabled[layer];
  if (layer == vtkPlanetMapper::CLOUD_MASK)
  {
    on = on && Enabled[vtkPlanetMapper::CLOUDS];
  }
  vtkPlanetMapper::SetLayerTexture(Actor->GetProperty(), layer,
                                   on ? Layers[layer].Get() : nullptr);
  Mapper->SetLayerTiles(layer, on ? Tiles[layer].Get() : nullptr);
}

//------------------------------------------------------------------------------
void Viewer::Rotate(double deg)
{
  Rotation += deg;
  if (!UseUtc)
  {
    SunLon -= deg; // the sun stays where it is in the sky
  }
  OrientPlanet();
  PlaceSun();
}

//------------------------------------------------------------------------------
bool Viewer::WritePNG(const std::string& file)
{
  RenderComplete();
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
  for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
  {
    if (Tiles[l])
    {
      std::cout << "  " << kLayerOptions[l] << " " << Tiles[l]->GetFileName() << ": "
                << Tiles[l]->GetWidth() << "x" << Tiles[l]->GetHeight() << ", "
                << Mapper->GetNumberOfTilesRead(l) << " tiles read, "
                << Mapper->GetNumberOfResidentTiles(l) << " resident ("
                << (Mapper->GetTileCacheBytes(l) >> 20) << " MiB of GPU memory)\n";
    }
  }
  return true;
}

} // namespace planetviewer

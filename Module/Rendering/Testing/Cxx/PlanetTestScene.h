// A planet scene for the mapper tests: a textured sphere of radius 1 (north
// along +z, Greenwich meridian towards -x) through vtkTangentSpaceFilter into
// vtkPlanetMapper, one white scene light (the seed's sun at (15,15,15) unless
// moved), a camera placed by geographic longitude and latitude.
#ifndef PlanetTestScene_h
#define PlanetTestScene_h

#include "vtkPlanetMapper.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkTexture.h"
#include "vtkTexturedSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace planet_test
{
/// World direction of geographic longitude/latitude (degrees) on the test
/// sphere turned by `rotationDeg` about +z.
inline void GeoDirection(double lonDeg, double latDeg, double out[3], double rotationDeg = 0.0)
{
  const double lon = (lonDeg + 180.0 + rotationDeg) * M_PI / 180.0, lat = latDeg * M_PI / 180.0;
  out[0] = std::cos(lat) * std::cos(lon);
  out[1] = std::cos(lat) * std::sin(lon);
  out[2] = std::sin(lat);
}

/// Linear to sRGB display levels (0..255, not rounded; clamped to [0, 1] first).
inline double DisplayLevel(double linear)
{
  const double c = std::min(1.0, std::max(0.0, linear));
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return 255.0 * s;
}

/// sRGB display level (0..255) to linear.
inline double LinearOfLevel(double level)
{
  const double s = level / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

/// The world ray through the centre of pixel (x, y): its point on the near
/// plane and its unit direction.
inline void PixelRay(vtkRenderer* renderer, int x, int y, double origin[3], double direction[3])
{
  double nearPoint[4], farPoint[4];
  renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.0);
  renderer->DisplayToWorld();
  renderer->GetWorldPoint(nearPoint);
  renderer->SetDisplayPoint(x + 0.5, y + 0.5, 1.0);
  renderer->DisplayToWorld();
  renderer->GetWorldPoint(farPoint);
  for (int i = 0; i < 3; ++i)
  {
    origin[i] = nearPoint[i] / nearPoint[3];
    direction[i] = farPoint[i] / farPoint[3] - origin[i];
  }
  vtkMath::Normalize(direction);
}

/// The point of the unit sphere at the origin seen through pixel (x, y); false off the disc.
inline bool SurfaceUnderPixel(vtkRenderer* renderer, int x, int y, double point[3])
{
  double o[3], d[3];
  PixelRay(renderer, x, y, o, d);
  const double b = vtkMath::Dot(o, d), c = vtkMath::Dot(o, o) - 1.0, disc = b * b - c;
  if (disc <= 0.0)
  {
    return false;
  }
  const double t = -b - std::sqrt(disc);
  for (int i = 0; i < 3; ++i)
  {
    point[i] = o[i] + t * d[i];
  }
  return true;
}

/// What pixel (x, y) shows of the unit sphere lit from `lightPosition`: 0 off the disc, 1 unlit, 2
/// lit.
inline int PixelSide(vtkRenderer* renderer, const double lightPosition[3], int x, int y)
{
  double p[3], l[3];
  if (!SurfaceUnderPixel(renderer, x, y, p))
  {
    return 0;
  }
  for (int i = 0; i < 3; ++i)
  {
    l[i] = lightPosition[i] - p[i];
  }
  return vtkMath::Dot(p, l) > 0.0 ? 2 : 1;
}

/**
 * The pixels of a `width` x `height` view of the unit sphere that lie within
 * `reach` pixels of one whose surface faces a light at `lightPosition` the
 * other way (lit against unlit): the band along the terminator. 1 in the band.
 */
inline std::vector<char> TerminatorBand(vtkRenderer* renderer, const double lightPosition[3],
                                        int width, int height, int reach)
{
  std::vector<char> side(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      side[y * width + x] = static_cast<char>(PixelSide(renderer, lightPosition, x, y));
    }
  }
  std::vector<char> band(side.size(), 0);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const char here = side[y * width + x];
      for (int j = std::max(0, y - reach); here && j <= std::min(height - 1, y + reach); ++j)
      {
        for (int i = std::max(0, x - reach); i <= std::min(width - 1, x + reach); ++i)
        {
          const char there = side[j * width + i];
          band[y * width + x] |= there && there != here;
        }
      }
    }
  }
  return band;
}

/// Reads a bundled texture (path relative to the -D data directory).
inline vtkSmartPointer<vtkImageData> ReadImage(int argc, char* argv[], const char* relative)
{
  char* path = vtkTestUtilities::ExpandDataFileName(argc, argv, relative);
  const std::string file(path);
  delete[] path;
  vtkSmartPointer<vtkImageReader2> reader = vtkSmartPointer<vtkImageReader2>::Take(
    vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    std::cerr << "FAILED: cannot read texture " << file << "\n";
    return nullptr;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

/// A constant or generated image: f(u, v) returns the components.
inline vtkSmartPointer<vtkImageData> MakeImage(
  int w, int h, int nc, const std::function<void(double, double, unsigned char*)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, nc);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      f((i + 0.5) / w, (j + 0.5) / h, p + nc * (j * w + i));
    }
  }
  return image;
}

struct Scene
{
  vtkNew<vtkTexturedSphereSource> Sphere;
  vtkNew<vtkTangentSpaceFilter> Frames;
  vtkNew<vtkPlanetMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkLight> Sun;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;

  explicit Scene(int width = 400, int height = 400, int resolution = 128)
  {
    Sphere->SetRadius(1.0);
    Sphere->SetThetaResolution(2 * resolution);
    Sphere->SetPhiResolution(resolution);
    Frames->SetInputConnection(Sphere->GetOutputPort());
    Mapper->SetInputConnection(Frames->GetOutputPort());
    Actor->SetMapper(Mapper);
    Actor->GetProperty()->SetColor(1, 1, 1);
    Actor->GetProperty()->SetAmbient(0.0);
    Actor->GetProperty()->SetDiffuse(1.0);
    Actor->GetProperty()->SetSpecular(0.0);
    Renderer->AddActor(Actor);
    Renderer->SetBackground(0, 0, 0);
    Sun->SetLightTypeToSceneLight();
    Sun->SetPositional(true);
    Sun->SetConeAngle(180.0);
    Sun->SetPosition(15, 15, 15);
    Sun->SetFocalPoint(0, 0, 0);
    Sun->SetColor(1, 1, 1);
    Renderer->AddLight(Sun);
    Window->SetMultiSamples(0);
    Window->SetSize(width, height);
    Window->AddRenderer(Renderer);
    Interactor->SetRenderWindow(Window);
    LookFrom(0, 0);
  }

  /// Turns the planet about its axis (the actor's orientation).
  void RotatePlanet(double deg)
  {
    Rotation = deg;
    Actor->SetOrientation(0, 0, deg);
  }
  double Rotation = 0.0;

  void SetLayer(int layer, vtkImageData* image)
  {
    if (!image)
    {
      vtkPlanetMapper::SetLayerTexture(Actor->GetProperty(), layer, nullptr);
      return;
    }
    vtkNew<vtkTexture> t;
    t->SetInputData(image);
    vtkPlanetMapper::SetLayerTexture(Actor->GetProperty(), layer, t);
  }

  /// Camera looking at the centre from geographic (lon, lat), `distance` radii away.
  void LookFrom(double lonDeg, double latDeg, double distance = 4.4)
  {
    double d[3];
    GeoDirection(lonDeg, latDeg, d, Rotation);
    vtkCamera* cam = Renderer->GetActiveCamera();
    cam->SetFocalPoint(0, 0, 0);
    cam->SetPosition(distance * d[0], distance * d[1], distance * d[2]);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(30);
    Renderer->ResetCameraClippingRange();
  }

  /// The sun 26 radii away (as far as (15,15,15)) above geographic (lon, lat).
  void SunFrom(double lonDeg, double latDeg)
  {
    double d[3];
    GeoDirection(lonDeg, latDeg, d, Rotation);
    Sun->SetPosition(26 * d[0], 26 * d[1], 26 * d[2]);
  }

  void Render() { Window->Render(); }

  /// A camera and sun placement (geographic degrees).
  struct View
  {
    double Lon, Lat, SunLon, SunLat;
  };

  /// Replaces the single view by four in a 2x2 grid (row-major from the top
  /// left), each with its own camera and sun, all drawing the same actor and
  /// mapper.
  void UseFourViews(const View views[4])
  {
    Window->RemoveRenderer(Renderer);
    for (int k = 0; k < 4; ++k)
    {
      vtkNew<vtkRenderer> ren;
      const double x = (k % 2) * 0.5, y = (k < 2) ? 0.5 : 0.0;
      ren->SetViewport(x, y, x + 0.5, y + 0.5);
      ren->AddActor(Actor);
      vtkNew<vtkLight> sun;
      sun->DeepCopy(Sun);
      double d[3];
      GeoDirection(views[k].SunLon, views[k].SunLat, d, Rotation);
      sun->SetPosition(26 * d[0], 26 * d[1], 26 * d[2]);
      ren->AddLight(sun);
      GeoDirection(views[k].Lon, views[k].Lat, d, Rotation);
      vtkCamera* cam = ren->GetActiveCamera();
      cam->SetFocalPoint(0, 0, 0);
      cam->SetPosition(4.4 * d[0], 4.4 * d[1], 4.4 * d[2]);
      cam->SetViewUp(0, 0, 1);
      cam->SetViewAngle(30);
      ren->ResetCameraClippingRange();
      Window->AddRenderer(ren);
    }
  }

  /// Loads the bundled Earth layers (day, night, clouds and their mask).
  bool LoadEarth(int argc, char* argv[])
  {
    auto day = ReadImage(argc, argv, "Textures/earth_day.jpg");
    auto night = ReadImage(argc, argv, "Textures/earth_night.jpg");
    auto clouds = ReadImage(argc, argv, "Textures/earth_clouds.jpg");
    SetLayer(vtkPlanetMapper::DAY, day);
    SetLayer(vtkPlanetMapper::NIGHT, night);
    SetLayer(vtkPlanetMapper::CLOUDS, clouds);
    SetLayer(vtkPlanetMapper::CLOUD_MASK, clouds);
    return day && night && clouds;
  }

  /// The rendered RGB image.
  vtkSmartPointer<vtkImageData> Capture()
  {
    Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
  }
};

/// Failed checks of this test program.
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Prints and counts one check.
inline void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  Failures() += ok ? 0 : 1;
}

inline const unsigned char* Pixel(vtkImageData* image, int x, int y)
{
  return static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
}

/// Whether pixel (x, y) is within `tolerance` levels of (r, g, b); prints it.
inline bool PixelNear(vtkImageData* image, int x, int y, int r, int g, int b, int tolerance)
{
  const unsigned char* c = Pixel(image, x, y);
  std::cout << "  pixel (" << x << ", " << y << ") = " << int(c[0]) << " " << int(c[1]) << " "
            << int(c[2]) << ", want " << r << " " << g << " " << b << "\n";
  return std::abs(c[0] - r) <= tolerance && std::abs(c[1] - g) <= tolerance &&
    std::abs(c[2] - b) <= tolerance;
}

/// Largest per-channel difference of two equally sized RGB captures, and the
/// number of pixels that differ by more than `tolerance` levels.
/// With `where`, only the pixels where it is nonzero count.
inline int MaxDifference(vtkImageData* a, vtkImageData* b, int tolerance, vtkIdType* over = nullptr,
                         const std::vector<char>* where = nullptr)
{
  auto* pa = static_cast<unsigned char*>(a->GetScalarPointer());
  auto* pb = static_cast<unsigned char*>(b->GetScalarPointer());
  const int nc = a->GetNumberOfScalarComponents();
  const vtkIdType n = a->GetNumberOfPoints() * nc;
  int worst = 0;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (where && !(*where)[i / nc])
    {
      continue;
    }
    const int d = std::abs(int(pa[i]) - int(pb[i]));
    worst = std::max(worst, d);
    count += d > tolerance;
  }
  if (over)
  {
    *over = count;
  }
  return worst;
}
} // namespace planet_test

#endif

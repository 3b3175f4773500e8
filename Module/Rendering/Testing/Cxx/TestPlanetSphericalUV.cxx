// Spherical texture coordinates (computed per fragment from the surface
// direction), on pixels:
// - a coarse icosphere without texture coordinates draws the Earth's day map
//   within a few levels of the uv sphere with its mesh coordinates (away from
//   the silhouette);
// - no seam line where u wraps, at any mip level (three distances): the wrap
//   column differs from its neighbours no more than the texture does there;
// - the normal-mapped Moon on the sphere's own east/north frame equals the
//   tangent-filter path within a few levels;
// - vtkSphereSource (no texture coordinates) draws without a warning;
// - and with mesh coordinates, vtkSphereSource + vtkTextureMapToSphere through
//   vtkTangentSpaceFilter (seams cut): no streak where u wraps (with the cut
//   off, the streak is there, which shows the test sees it).
#include "PlanetTestScene.h"

#include "vtkIcosphereSource.h"
#include "vtkSphereSource.h"
#include "vtkTextureMapToSphere.h"

using namespace planet_test;

namespace
{
/// Mean and largest red/green/blue difference inside a centred disc of
/// `radius` pixels, and the share of values more than 8 levels off.
void DiscDifference(vtkImageData* a, vtkImageData* b, double radius, double& mean, int& worst,
                    double* over8 = nullptr)
{
  int dims[3];
  a->GetDimensions(dims);
  double sum = 0.0;
  long n = 0, off = 0;
  worst = 0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      if (std::hypot(i + 0.5 - dims[0] / 2.0, j + 0.5 - dims[1] / 2.0) > radius)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int d = std::abs(Pixel(a, i, j)[k] - Pixel(b, i, j)[k]);
        sum += d;
        worst = std::max(worst, d);
        off += d > 8;
        ++n;
      }
    }
  }
  mean = n ? sum / n : 0.0;
  if (over8)
  {
    *over8 = n ? 100.0 * off / n : 0.0;
  }
}

vtkSmartPointer<vtkPolyData> Icosphere(int subdivisions)
{
  vtkNew<vtkIcosphereSource> source;
  source->SetSubdivisions(subdivisions);
  source->Update();
  return source->GetOutput();
}

/// Disc radius in pixels of the unit sphere seen from `distance` (30 degrees).
double DiscRadius(int height, double distance)
{
  return (height / 2.0) * std::tan(std::asin(1.0 / distance)) / std::tan(M_PI / 12.0);
}

void IcosphereLikeUVSphere(int argc, char* argv[])
{
  Scene s(400, 400, 256);
  s.LookFrom(30, 20);
  s.SunFrom(10, 10);
  auto day = ReadImage(argc, argv, "Textures/earth_day.jpg");
  s.SetLayer(vtkPlanetMapper::DAY, day);
  auto uvSphere = s.Capture();
  vtkNew<vtkPlanetMapper> spherical;
  spherical->SetSphericalTextureCoordinates(true);
  spherical->SetInputData(Icosphere(5));
  vtkNew<vtkTest::ErrorObserver> messages;
  spherical->AddObserver(vtkCommand::WarningEvent, messages);
  s.Actor->SetMapper(spherical);
  auto ico = s.Capture();
  double mean, over8;
  int worst;
  DiscDifference(uvSphere, ico, 0.8 * DiscRadius(400, 4.4), mean, worst, &over8);
  std::cout << "  icosphere (20480 triangles, no uv) vs uv sphere: mean " << mean << ", max "
            << worst << " levels, " << over8 << " % of values off by > 8, inside 0.8 of the disc"
            << " (the facets move sharp coasts by a pixel); layers " << spherical->GetLayerKey()
            << "\n";
  Expect(messages->GetWarningMessage().empty() && mean < 1.0 && over8 < 1.0,
         "an icosphere without texture coordinates draws the day map as the uv sphere does");
}

void NoSeamAtTheWrap()
{
  // Smooth across the wrap (u = 0 at +x, geographic 180 here) and at its
  // brightest there: the smallest mip level (the mean, 128) would show as a
  // dark line.
  auto texture = MakeImage(1024, 512, 3,
                           [](double u, double v, unsigned char* p)
                           {
                             const double c = std::cos(2 * M_PI * u) * std::sin(M_PI * v);
                             p[0] = p[1] = p[2] = static_cast<unsigned char>(128 + 100 * c);
                           });
  for (double distance : { 2.5, 6.0, 20.0 })
  {
    Scene s(400, 400, 16);
    vtkNew<vtkPlanetMapper> spherical;
    spherical->SetSphericalTextureCoordinates(true);
    spherical->SetInputData(Icosphere(4));
    s.Actor->SetMapper(spherical);
    s.SetLayer(vtkPlanetMapper::DAY, texture);
    // The wrap a little off the disc's centre line, so that it crosses pixel
    // quads instead of running between them.
    s.LookFrom(180, 0, distance);
    s.SunFrom(180, 0);
    s.RotatePlanet(0.5); // after placing the camera, which would turn with it
    auto image = s.Capture();
    // Every column near the centre against the columns 3 px aside.
    const int rows = std::min(190, static_cast<int>(0.7 * DiscRadius(400, distance)));
    int worst = 0;
    for (int j = 200 - rows; j <= 200 + rows; ++j)
    {
      for (int x = 192; x <= 208; ++x)
      {
        const int side = (Pixel(image, x - 3, j)[0] + Pixel(image, x + 3, j)[0]) / 2;
        worst = std::max(worst, std::abs(Pixel(image, x, j)[0] - side));
      }
    }
    std::cout << "  distance " << distance << ": the wrap column differs from its neighbours by "
              << worst << " levels at most\n";
    Expect(worst <= 3,
           "no seam line at the wrap, " + std::to_string(int(distance)) +
             " radii away (another mip level)");
  }
}

void MoonOnTheSpheresFrame(int argc, char* argv[])
{
  Scene s(400, 400, 256);
  s.LookFrom(20, 10);
  s.SunFrom(80, 10);
  s.SetLayer(vtkPlanetMapper::DAY, ReadImage(argc, argv, "Textures/moon_color.jpg"));
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP, ReadImage(argc, argv, "Textures/moon_normal.png"));
  s.Mapper->SetNormalMapGreenUp(false);
  auto tangents = s.Capture();
  s.Mapper->SetSphericalTextureCoordinates(true);
  auto frame = s.Capture();
  double mean;
  int worst;
  DiscDifference(tangents, frame, 0.8 * DiscRadius(400, 4.4), mean, worst);
  std::cout << "  Moon, sphere's frame vs tangent filter: mean " << mean << ", max " << worst
            << " levels; layers " << s.Mapper->GetLayerKey() << "\n";
  Expect(mean < 0.5 && worst <= 12 &&
           s.Mapper->GetLayerKey().find("normalmap(sphere)") != std::string::npos,
         "the normal-mapped Moon on the sphere's frame: the tangent-filter path's image");
}

void SphereSourceWithoutUV()
{
  Scene s(120, 120, 16);
  s.SunFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY,
             MakeImage(8, 4, 3,
                       [](double, double, unsigned char* p)
                       { p[0] = 200, p[1] = 100, p[2] = 50; }));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPlanetMapper> spherical;
  spherical->SetSphericalTextureCoordinates(true);
  spherical->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> messages;
  spherical->AddObserver(vtkCommand::WarningEvent, messages);
  s.Actor->SetMapper(spherical);
  auto image = s.Capture();
  Expect(messages->GetWarningMessage().empty() && spherical->GetLayerUsed(vtkPlanetMapper::DAY) &&
           Pixel(image, 60, 60)[0] > Pixel(image, 60, 60)[1] &&
           Pixel(image, 60, 60)[1] > Pixel(image, 60, 60)[2],
         "vtkSphereSource without texture coordinates: the day layer drawn, no warning");
}
/// Smooth across the wrap (u = 0) and brightest there.
vtkSmartPointer<vtkImageData> BrightAtTheWrap()
{
  return MakeImage(1024, 512, 3,
                   [](double u, double v, unsigned char* p)
                   {
                     const double c = std::cos(2 * M_PI * u) * std::sin(M_PI * v);
                     p[0] = p[1] = p[2] = static_cast<unsigned char>(128 + 100 * c);
                   });
}

/// Largest difference of a column near the image's centre from the columns
/// 3 px either side, over the middle rows.
int CentreLine(vtkImageData* image, int rows)
{
  int worst = 0;
  for (int j = 200 - rows; j <= 200 + rows; ++j)
  {
    for (int x = 192; x <= 208; ++x)
    {
      const int side = (Pixel(image, x - 3, j)[0] + Pixel(image, x + 3, j)[0]) / 2;
      worst = std::max(worst, std::abs(Pixel(image, x, j)[0] - side));
    }
  }
  return worst;
}

void SeamCutNoStreak()
{
  int streak[2];
  for (bool cut : { true, false })
  {
    Scene s(400, 400, 16);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(48);
    sphere->SetRadius(1.0);
    vtkNew<vtkTextureMapToSphere> map;
    map->SetInputConnection(sphere->GetOutputPort());
    map->PreventSeamOff();
    map->AutomaticSphereGenerationOff();
    map->SetCenter(0, 0, 0);
    s.Frames->SetInputConnection(map->GetOutputPort());
    s.Frames->SetCutPeriodicSeams(cut);
    s.Frames->Update();
    // Where u wraps: the equator point whose u is 0.
    vtkPolyData* out = s.Frames->GetOutput();
    vtkDataArray* tc = out->GetPointData()->GetTCoords();
    double seam[3] = { 1, 0, 0 }, best = 1e300;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const double score = std::abs(out->GetPoint(i)[2]) + std::abs(tc->GetComponent(i, 0));
      if (score < best)
      {
        best = score;
        out->GetPoint(i, seam);
      }
    }
    const double lon = std::atan2(seam[1], seam[0]) * 180.0 / M_PI - 180.0;
    s.SetLayer(vtkPlanetMapper::DAY, BrightAtTheWrap());
    s.LookFrom(lon, 0, 4.4);
    s.SunFrom(lon, 0);
    s.RotatePlanet(0.4); // the seam across pixel quads, not between them
    streak[cut ? 0 : 1] = CentreLine(s.Capture(), 120);
  }
  std::cout << "  vtkTextureMapToSphere's seam: the centre column differs by " << streak[0]
            << " levels with the seam cut, " << streak[1] << " without\n";
  Expect(streak[0] <= 3 && streak[1] > 20, "a cut seam draws no streak (an uncut one does)");
}
} // namespace

int TestPlanetSphericalUV(int argc, char* argv[])
{
  IcosphereLikeUVSphere(argc, argv);
  NoSeamAtTheWrap();
  MoonOnTheSpheresFrame(argc, argv);
  SphereSourceWithoutUV();
  SeamCutNoStreak();
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

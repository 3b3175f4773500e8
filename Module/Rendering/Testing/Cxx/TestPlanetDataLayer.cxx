// The data layer (vtkPlanetMapper::SetDataLayerMode): scalars coloured through
// the mapper's lookup table, with VTK's switches (point or cell field data by
// name, scalar range, interpolation before mapping), blended over the day
// colour and lit by the sun. At sampled pixels whose surface point and sun
// are known, each colour is the table's colour times the Lambert factor in
// linear light, within 2 display levels; NaN shows the day colour; an opacity
// blends exactly; below and above the clouds are ordered as documented;
// values outside the range are transparent only when asked; without scalar
// colours the image is the one without data, bit for bit.
#include "PlanetTestScene.h"

#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkTestErrorObserver.h"

#include <limits>

namespace
{
using planet_test::DisplayLevel;
using planet_test::Expect;
using planet_test::LinearOfLevel;

const int kSize = 200;
const int kDay = 100;                      // the day colour's level (grey)
const double kSun[2] = { 40.0, 20.0 };     // the sun above this longitude, latitude
const double kLow = 0.2, kHigh = 0.8;      // the north's and the band's values

vtkSmartPointer<vtkImageData> Grey(int value)
{
  return planet_test::MakeImage(8, 4, 3, [=](double, double, unsigned char* p) { p[0] = p[1] = p[2] = value; });
}

/// North of z = 0.35 kLow, south of -0.35 NaN, the band between `band`.
vtkSmartPointer<vtkDoubleArray> Values(vtkPolyData* mesh, double band)
{
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("value");
  values->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const double z = mesh->GetPoint(i)[2];
    values->SetValue(i, z > 0.35 ? kLow : z < -0.35 ? std::numeric_limits<double>::quiet_NaN() : band);
  }
  return values;
}

/// Two colours: below 0.5 orange, from 0.5 blue; range 0 to 1.
vtkSmartPointer<vtkLookupTable> TwoColours()
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(2);
  lut->SetTableValue(0, 0.9, 0.5, 0.1, 1.0);
  lut->SetTableValue(1, 0.1, 0.4, 0.8, 1.0);
  lut->SetTableRange(0.0, 1.0);
  lut->Build();
  return lut;
}

struct DataScene : planet_test::Scene
{
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkLookupTable> Table = TwoColours();
  double SunPosition[3];

  DataScene()
    : Scene(kSize, kSize, 96)
  {
    SetLayer(vtkPlanetMapper::DAY, Grey(kDay));
    LookFrom(0, 0);
    SunFrom(kSun[0], kSun[1]);
    Sun->GetPosition(SunPosition);
    Frames->Update();
    Mesh = vtkSmartPointer<vtkPolyData>::New();
    Mesh->DeepCopy(Frames->GetOutput());
    Mapper->SetInputData(Mesh);
    Mapper->SetLookupTable(Table);
    Mapper->SetScalarRange(0.0, 1.0);
    Mapper->SetScalarModeToUsePointFieldData();
    Mapper->SelectColorArray("value");
  }

  /// The Lambert factor at pixel (x, y), or -1 off the disc.
  double Lambert(int x, int y)
  {
    double p[3], l[3];
    if (!planet_test::SurfaceUnderPixel(Renderer, x, y, p))
    {
      return -1.0;
    }
    for (int i = 0; i < 3; ++i)
    {
      l[i] = SunPosition[i] - p[i];
    }
    vtkMath::Normalize(l);
    return vtkMath::Dot(p, l);
  }

  /// Lit pixels well inside a region: `where` tests the surface point's z.
  std::vector<std::pair<int, int>> Samples(const std::function<bool(double)>& where)
  {
    std::vector<std::pair<int, int>> samples;
    for (int y = 8; y < kSize - 8; y += 6)
    {
      for (int x = 8; x < kSize - 8; x += 6)
      {
        double p[3];
        if (planet_test::SurfaceUnderPixel(Renderer, x, y, p) && where(p[2]) &&
          this->Lambert(x, y) > 0.25)
        {
          samples.emplace_back(x, y);
        }
      }
    }
    return samples;
  }
};

/// The table's colour of `value` as display levels.
void TableColour(vtkLookupTable* lut, double value, double rgb[3])
{
  const unsigned char* c = lut->MapValue(value);
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = c[k];
  }
}

/// Largest difference (levels) between the image and `expected(x, y, channel)` at `samples`.
double WorstAt(vtkImageData* image, const std::vector<std::pair<int, int>>& samples,
               const std::function<double(int, int, int)>& expected)
{
  double worst = 0.0;
  for (const auto& s : samples)
  {
    const unsigned char* p = planet_test::Pixel(image, s.first, s.second);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(p[k] - expected(s.first, s.second, k)));
    }
  }
  return worst;
}

std::string Levels(double worst, std::size_t samples)
{
  return " (worst " + std::to_string(worst) + " levels over " + std::to_string(samples) +
    " pixels)";
}
} // namespace

int TestPlanetDataLayer(int, char*[])
{
  DataScene s;
  auto plain = s.Capture(); // no scalars: no data layer
  const std::string plainKey = s.Mapper->GetLayerKey();
  s.Mesh->GetPointData()->AddArray(Values(s.Mesh, kHigh));
  s.Mesh->Modified();

  auto north = s.Samples([](double z) { return z > 0.5; });
  auto south = s.Samples([](double z) { return z < -0.5; });
  auto band = s.Samples([](double z) { return std::abs(z) < 0.2; });
  Expect(north.size() > 20 && south.size() > 20 && band.size() > 20, "enough lit samples in each region");
  double low[3], high[3];
  TableColour(s.Table, kLow, low);
  TableColour(s.Table, kHigh, high);
  auto lit = [&](const double colour[3])
  {
    return [&s, colour](int x, int y, int k) { return DisplayLevel(LinearOfLevel(colour[k]) * s.Lambert(x, y)); };
  };

  // Below the clouds (the default), opacity 1.
  auto below = s.Capture();
  Expect(s.Mapper->GetLayerKey().find("data(below clouds)") != std::string::npos,
    "the layer key names the data layer: " + s.Mapper->GetLayerKey());
  double w = WorstAt(below, north, lit(low));
  Expect(w <= 2.0, "the north shows the table's low colour times the Lambert factor" + Levels(w, north.size()));
  w = WorstAt(below, band, lit(high));
  Expect(w <= 2.0, "the band shows the table's high colour times the Lambert factor" + Levels(w, band.size()));
  w = WorstAt(below, south, [&](int x, int y, int) { return planet_test::Pixel(plain, x, y)[0]; });
  Expect(w <= 1.0, "NaN is transparent: the day colour shows" + Levels(w, south.size()));

  // Interpolated before mapping (VTK's colour texture): the same colours.
  s.Mapper->InterpolateScalarsBeforeMappingOn();
  auto interpolated = s.Capture();
  w = std::max(WorstAt(interpolated, north, lit(low)), WorstAt(interpolated, band, lit(high)));
  Expect(w <= 2.0, "interpolated before mapping: the same colours" + Levels(w, north.size() + band.size()));
  w = WorstAt(interpolated, south, [&](int x, int y, int) { return planet_test::Pixel(plain, x, y)[0]; });
  Expect(w <= 1.0, "interpolated before mapping: NaN transparent" + Levels(w, south.size()));
  s.Mapper->InterpolateScalarsBeforeMappingOff();

  // Opacity 0.4: an exact blend in linear light.
  s.Mapper->SetDataOpacity(0.4);
  auto blended = s.Capture();
  w = WorstAt(blended, band,
    [&](int x, int y, int k)
    {
      return DisplayLevel((0.6 * LinearOfLevel(kDay) + 0.4 * LinearOfLevel(high[k])) * s.Lambert(x, y));
    });
  Expect(w <= 2.0, "opacity 0.4 blends the data over the day colour" + Levels(w, band.size()));
  s.Mapper->SetDataOpacity(1.0);

  // Clouds of density 0.5 (white, their mask 128): below them the data is
  // veiled, above them it is not.
  s.SetLayer(vtkPlanetMapper::CLOUDS, Grey(255));
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, Grey(128));
  const double d = 128.0 / 255.0;
  auto underClouds = s.Capture();
  w = WorstAt(underClouds, band,
    [&](int x, int y, int k)
    { return DisplayLevel(((1.0 - d) * LinearOfLevel(high[k]) + d) * s.Lambert(x, y)); });
  Expect(w <= 2.0, "below the clouds: the data veiled by them" + Levels(w, band.size()));
  s.Mapper->SetDataLayerMode(vtkPlanetMapper::DATA_ABOVE_CLOUDS);
  auto overClouds = s.Capture();
  Expect(s.Mapper->GetLayerKey().find("data(above clouds)") != std::string::npos,
    "the layer key names the mode: " + s.Mapper->GetLayerKey());
  w = WorstAt(overClouds, band, lit(high));
  Expect(w <= 2.0, "above the clouds: the data as it is, lit" + Levels(w, band.size()));
  w = WorstAt(overClouds, south, [&](int x, int y, int) { return planet_test::Pixel(underClouds, x, y)[0]; });
  Expect(w <= 1.0, "above the clouds, NaN: the clouded day shows" + Levels(w, south.size()));
  s.SetLayer(vtkPlanetMapper::CLOUDS, nullptr);
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, nullptr);
  s.Mapper->SetDataLayerMode(vtkPlanetMapper::DATA_BELOW_CLOUDS);

  // Cell data by name: the same colours.
  vtkNew<vtkDoubleArray> cells;
  cells->SetName("cellvalue");
  cells->SetNumberOfTuples(s.Mesh->GetNumberOfCells());
  cells->Fill(kHigh);
  s.Mesh->GetCellData()->AddArray(cells);
  s.Mesh->Modified();
  s.Mapper->SetScalarModeToUseCellFieldData();
  s.Mapper->SelectColorArray("cellvalue");
  auto cellImage = s.Capture();
  w = WorstAt(cellImage, north, lit(high));
  Expect(w <= 2.0, "cell scalars: the table's colour lit" + Levels(w, north.size()));
  s.Mapper->SetScalarModeToUsePointFieldData();
  s.Mapper->SelectColorArray("value");

  // Values outside the range: clamped (VTK's way), or transparent when asked.
  s.Mesh->GetPointData()->RemoveArray("value");
  s.Mesh->GetPointData()->AddArray(Values(s.Mesh, 1.5));
  s.Mesh->Modified();
  auto clamped = s.Capture();
  w = WorstAt(clamped, band, lit(high));
  Expect(w <= 2.0, "above the range: the top colour, as VTK clamps" + Levels(w, band.size()));
  s.Mapper->SetDataTransparentOutsideRange(true);
  auto outside = s.Capture();
  w = WorstAt(outside, band, [&](int x, int y, int) { return planet_test::Pixel(plain, x, y)[0]; });
  Expect(w <= 1.0, "above the range, transparent outside it: the day colour" + Levels(w, band.size()));
  w = WorstAt(outside, north, lit(low));
  Expect(w <= 2.0, "... and values in the range keep their colours" + Levels(w, north.size()));
  Expect(s.Table->GetNanColor()[3] == 1.0 && !s.Table->GetUseAboveRangeColor(),
    "the user's lookup table is not changed");

  // A colour transfer function cannot make the range transparent: one warning.
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, 0.9, 0.5, 0.1);
  ctf->AddRGBPoint(1.0, 0.1, 0.4, 0.8);
  vtkNew<vtkTest::ErrorObserver> warnings;
  s.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  s.Mapper->SetLookupTable(ctf);
  s.Capture();
  s.Render();
  Expect(warnings->GetWarning() &&
      warnings->GetWarningMessage().find("values outside the scalar range stay opaque") != std::string::npos,
    "a colour transfer function: one warning that the range stays opaque: " + warnings->GetWarningMessage());
  auto ctfImage = s.Capture();
  w = WorstAt(ctfImage, south, [&](int x, int y, int) { return planet_test::Pixel(plain, x, y)[0]; });
  Expect(w <= 1.0, "a colour transfer function: NaN transparent" + Levels(w, south.size()));
  double ctfLow[3];
  const unsigned char* c = ctf->MapValue(kLow);
  std::copy(c, c + 3, ctfLow);
  w = WorstAt(ctfImage, north, lit(ctfLow));
  Expect(w <= 2.0, "a colour transfer function: its continuous colours" + Levels(w, north.size()));
  s.Mapper->SetLookupTable(s.Table);
  s.Mapper->SetDataTransparentOutsideRange(false);

  // Without scalar colours: the image without data, bit for bit.
  s.Mapper->ScalarVisibilityOff();
  auto off = s.Capture();
  vtkIdType over = 0;
  const int worst = planet_test::MaxDifference(off, plain, 0, &over);
  Expect(worst == 0 && s.Mapper->GetLayerKey() == plainKey,
    "ScalarVisibility off: the image without data, bit for bit (" + std::to_string(over) + " values differ)");
  // The multiplying mode: no data layer code.
  s.Mapper->ScalarVisibilityOn();
  s.Mapper->SetDataLayerMode(vtkPlanetMapper::DATA_MULTIPLIES_DAY);
  s.Capture();
  Expect(s.Mapper->GetLayerKey() == plainKey, "DATA_MULTIPLIES_DAY: no data layer in the shader");
  return planet_test::Failures() == 0 ? 0 : 1;
}

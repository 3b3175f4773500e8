// The overlay sources: vtkPlanetGraticuleSource's meridians and parallels (how
// many, where, on the radius, in either longitude frame) and
// vtkPlanetShorelineReader's segments of a GMT multi-segment file (positions,
// '>' separators, comments; a bad line skipped and reported with its number;
// a missing or empty file an error naming it).
#include "vtkPlanetGraticuleSource.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkPlanetShorelineReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

/// Longitude (with `atX` along +x) and latitude of a point, degrees.
void LonLat(const double p[3], double atX, double& lon, double& lat)
{
  lon = std::atan2(p[1], p[0]) * 180.0 / M_PI + atX;
  lon = std::remainder(lon, 360.0);
  lat = std::asin(p[2] / std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])) * 180.0 / M_PI;
}

// Each label on its line where it crosses the label latitude or longitude,
// its text from its value, the equator labelled once.
void GraticuleLabels(vtkPlanetGraticuleSource* grid)
{
  grid->SetLabelLatitude(10.0);
  grid->SetLabelLongitude(0.0);
  grid->Update();
  vtkPolyData* labels = grid->GetLabelOutput();
  auto* text = vtkStringArray::SafeDownCast(labels->GetPointData()->GetAbstractArray("Label"));
  vtkDataArray* lons = labels->GetPointData()->GetArray("Longitude");
  vtkDataArray* lats = labels->GetPointData()->GetArray("Latitude");
  Expect(text && lons && lats && labels->GetNumberOfPoints() == 17 &&
           labels->GetNumberOfVerts() == 17,
         "17 labels with text, longitude and latitude (" +
           std::to_string(labels->GetNumberOfPoints()) + ")");
  if (!text || !lons || !lats)
  {
    return;
  }
  double worst = 0.0;
  std::string all;
  for (vtkIdType i = 0; i < labels->GetNumberOfPoints(); ++i)
  {
    double p[3], lon = 0, lat = 0;
    labels->GetPoint(i, p);
    LonLat(p, 0.0, lon, lat);
    const bool meridian = !std::isnan(lons->GetTuple1(i));
    worst = std::max(worst, meridian
      ? std::abs(std::remainder(lon - lons->GetTuple1(i), 360.0)) + std::abs(lat - 10.0)
      : std::abs(lon) + std::abs(lat - lats->GetTuple1(i)));
    all += text->GetValue(i) + " ";
  }
  std::cout << "  labels: " << all << "\n";
  Expect(worst < 1e-9, "each label on its line at the label latitude or longitude");
  const std::string deg = "\xC2\xB0"; // the degree sign, UTF-8
  auto has = [&](const std::string& label) { return all.find(label + " ") != std::string::npos; };
  Expect(!has("-180" + deg) && has("180" + deg) && has("30" + deg + "W") &&
           has("150" + deg + "E") && has("60" + deg + "S") && has("30" + deg + "N"),
         "the texts: 180°, 30°W, 150°E, 60°S, 30°N");
  grid->SetLabelLatitude(0.0);
  grid->Update();
  Expect(grid->GetLabelOutput()->GetNumberOfPoints() == 16,
         "labels at the equator and 0°: the equator's is the meridian's (16 labels)");
}

void Graticule()
{
  vtkNew<vtkPlanetGraticuleSource> grid;
  grid->SetSpacing(30.0);
  grid->SetStep(2.0);
  grid->SetRadius(2.0);
  grid->Update();
  vtkPolyData* out = grid->GetOutput();
  vtkDataArray* lons = out->GetCellData()->GetArray("Longitude");
  vtkDataArray* lats = out->GetCellData()->GetArray("Latitude");
  int meridians = 0, parallels = 0;
  double worstRadius = 0.0, worstPlace = 0.0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const bool meridian = !std::isnan(lons->GetTuple1(c));
    meridians += meridian;
    parallels += !meridian;
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    out->GetLines()->GetCellAtId(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3], lon = 0, lat = 0;
      out->GetPoint(ids[k], p);
      worstRadius = std::max(worstRadius, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 2.0));
      LonLat(p, -180.0, lon, lat);
      const double off = meridian ? (std::abs(lat) > 89.999 ? 0.0 : std::abs(std::remainder(lon - lons->GetTuple1(c), 360.0)))
                                  : std::abs(lat - lats->GetTuple1(c));
      worstPlace = std::max(worstPlace, off);
    }
  }
  Expect(meridians == 12 && parallels == 5,
    "spacing 30: 12 meridians and 5 parallels (" + std::to_string(meridians) + ", " + std::to_string(parallels) + ")");
  Expect(worstRadius < 1e-12 && worstPlace < 1e-9, "every point on the sphere at its longitude or latitude");
  grid->SetLongitudeAtX(0.0);
  grid->Update();
  double p[3], lon = 0, lat = 0;
  grid->GetOutput()->GetPoint(grid->GetOutput()->GetLines()->GetData()->GetValue(1), p); // a meridian's first point
  LonLat(p, 0.0, lon, lat);
  Expect(std::abs(lat + 90.0) < 1e-9, "a meridian starts at the south pole");
  GraticuleLabels(grid);
}

void Shorelines()
{
  const std::string file = "TestPlanetOverlaySources-coast.txt";
  {
    std::ofstream out(file);
    out << "# from gmt coast -M -W\n> Shore Bin # 0, Level 1\n20 79\n18.5 79.5\n17 80\n"
        << "> Shore Bin # 1\n-70 -33\nnot a point\n-71 -34\n-72 -35\n";
  }
  vtkNew<vtkTest::ErrorObserver> messages;
  vtkNew<vtkPlanetShorelineReader> reader;
  reader->AddObserver(vtkCommand::WarningEvent, messages);
  reader->SetFileName(file.c_str());
  reader->SetRadius(1.0);
  reader->SetLongitudeAtX(0.0);
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  double p[3], lon = 0, lat = 0;
  out->GetPoint(0, p);
  LonLat(p, 0.0, lon, lat);
  Expect(out->GetNumberOfLines() == 2 && out->GetNumberOfPoints() == 6,
    "two segments, six points (" + std::to_string(out->GetNumberOfLines()) + ", " +
      std::to_string(out->GetNumberOfPoints()) + ")");
  Expect(std::abs(lon - 20.0) < 1e-9 && std::abs(lat - 79.0) < 1e-9, "the first point at 20 E 79 N");
  Expect(reader->GetSkippedLines() == 1 && messages->GetWarning() &&
      messages->GetWarningMessage().find("line 8") != std::string::npos,
    "the bad line skipped, reported with its number: " + messages->GetWarningMessage());
  std::remove(file.c_str());

  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkPlanetShorelineReader> missing;
  missing->AddObserver(vtkCommand::ErrorEvent, errors);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  missing->SetFileName("no-such-coast.txt");
  missing->Update();
  Expect(errors->GetError() && errors->GetErrorMessage().find("no-such-coast.txt") != std::string::npos,
    "a missing file: an error naming it");
}
} // namespace

int TestPlanetOverlaySources(int, char*[])
{
  Graticule();
  Shorelines();
  return failures == 0 ? 0 : 1;
}

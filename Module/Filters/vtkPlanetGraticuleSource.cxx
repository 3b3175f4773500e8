#include "vtkPlanetGraticuleSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkPlanetGraticuleSource);

namespace
{
constexpr double kDegree = 3.14159265358979323846 / 180.0;

/// The point at (lon, lat) degrees on the sphere.
void AtGeographic(double lon, double lat, double radius, double longitudeAtX, double p[3])
{
  const double a = (lon - longitudeAtX) * kDegree, b = lat * kDegree;
  p[0] = radius * std::cos(b) * std::cos(a);
  p[1] = radius * std::cos(b) * std::sin(a);
  p[2] = radius * std::sin(b);
}

/// "30°E", "30°W", "0°", "180°"; for a latitude "N" or "S" instead.
std::string DegreeLabel(double value, bool latitude)
{
  char number[32];
  std::snprintf(number, sizeof(number), "%g", std::abs(value));
  std::string label = std::string(number) + "\xC2\xB0"; // the degree sign, UTF-8
  const bool signless = std::abs(value) < 1e-9 || (!latitude && std::abs(value) > 180.0 - 1e-9);
  if (!signless)
  {
    label += latitude ? (value > 0 ? "N" : "S") : (value > 0 ? "E" : "W");
  }
  return label;
}

/// The labels' points, vertices and arrays.
struct Labels
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Vertices;
  vtkNew<vtkStringArray> Text;
  vtkNew<vtkDoubleArray> Longitudes, Latitudes;

  Labels()
  {
    Points->SetDataTypeToDouble();
    Text->SetName("Label");
    Longitudes->SetName("Longitude");
    Latitudes->SetName("Latitude");
  }

  void Add(const double p[3], const std::string& text, double lon, double lat)
  {
    Vertices->InsertNextCell(1);
    Vertices->InsertCellPoint(Points->InsertNextPoint(p));
    Text->InsertNextValue(text);
    Longitudes->InsertNextValue(lon);
    Latitudes->InsertNextValue(lat);
  }

  void Into(vtkPolyData* output)
  {
    output->SetPoints(Points);
    output->SetVerts(Vertices);
    output->GetPointData()->AddArray(Text);
    output->GetPointData()->AddArray(Longitudes);
    output->GetPointData()->AddArray(Latitudes);
  }
};

/// Appends the polyline through (lon, lat) for t from 0 to `count`, in degrees.
template <typename Position>
void AddLine(vtkPoints* points, vtkCellArray* lines, vtkIdType count, double radius,
             double longitudeAtX, const Position& at)
{
  lines->InsertNextCell(count + 1);
  for (vtkIdType k = 0; k <= count; ++k)
  {
    double lon = 0.0, lat = 0.0;
    at(k, lon, lat);
    double p[3];
    AtGeographic(lon, lat, radius, longitudeAtX, p);
    lines->InsertCellPoint(points->InsertNextPoint(p));
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkPlanetGraticuleSource::vtkPlanetGraticuleSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkPolyData* vtkPlanetGraticuleSource::GetLabelOutput()
{
  return this->GetOutput(1);
}

//------------------------------------------------------------------------------
int vtkPlanetGraticuleSource::RequestData(vtkInformation*, vtkInformationVector**,
                                          vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> longitudes, latitudes;
  longitudes->SetName("Longitude");
  latitudes->SetName("Latitude");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Labels labels;
  double at[3];
  bool meridianAtLabelLongitude = false;
  const auto meridianSteps = static_cast<vtkIdType>(std::ceil(180.0 / this->Step));
  const auto parallelSteps = static_cast<vtkIdType>(std::ceil(360.0 / this->Step));
  // Meridians from -180 up to (not with) 180, which is the same line.
  for (double lon = -180.0; lon < 180.0 - 1e-9; lon += this->Spacing)
  {
    AddLine(points, lines, meridianSteps, this->Radius, this->LongitudeAtX,
            [&](vtkIdType k, double& x, double& y)
            {
              x = lon;
              y = -90.0 + 180.0 * k / meridianSteps;
            });
    longitudes->InsertNextValue(lon);
    latitudes->InsertNextValue(nan);
    AtGeographic(lon, this->LabelLatitude, this->Radius, this->LongitudeAtX, at);
    labels.Add(at, DegreeLabel(lon, false), lon, nan);
    meridianAtLabelLongitude = meridianAtLabelLongitude ||
      std::abs(std::remainder(lon - this->LabelLongitude, 360.0)) < 1e-9;
  }
  // Parallels from the equator both ways, short of the poles.
  const auto bands = static_cast<int>(std::floor((90.0 - 1e-9) / this->Spacing));
  for (int b = -bands; b <= bands; ++b)
  {
    const double lat = b * this->Spacing;
    AddLine(points, lines, parallelSteps, this->Radius, this->LongitudeAtX,
            [&](vtkIdType k, double& x, double& y)
            {
              x = -180.0 + 360.0 * k / parallelSteps;
              y = lat;
            });
    longitudes->InsertNextValue(nan);
    latitudes->InsertNextValue(lat);
    if (!(meridianAtLabelLongitude && std::abs(lat - this->LabelLatitude) < 1e-9))
    {
      AtGeographic(this->LabelLongitude, lat, this->Radius, this->LongitudeAtX, at);
      labels.Add(at, DegreeLabel(lat, true), nan, lat);
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(longitudes);
  output->GetCellData()->AddArray(latitudes);
  labels.Into(vtkPolyData::GetData(outputVector, 1));
  return 1;
}

//------------------------------------------------------------------------------
void vtkPlanetGraticuleSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Spacing: " << this->Spacing << "\n";
  os << indent << "Step: " << this->Step << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "LongitudeAtX: " << this->LongitudeAtX << "\n";
  os << indent << "LabelLatitude: " << this->LabelLatitude << "\n";
  os << indent << "LabelLongitude: " << this->LabelLongitude << "\n";
}

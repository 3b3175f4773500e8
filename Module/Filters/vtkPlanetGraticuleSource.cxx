#include "vtkPlanetGraticuleSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkPlanetGraticuleSource);

namespace
{
constexpr double kDegree = 3.14159265358979323846 / 180.0;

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
    const double a = (lon - longitudeAtX) * kDegree, b = lat * kDegree;
    lines->InsertCellPoint(points->InsertNextPoint(radius * std::cos(b) * std::cos(a),
                                                   radius * std::cos(b) * std::sin(a),
                                                   radius * std::sin(b)));
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkPlanetGraticuleSource::vtkPlanetGraticuleSource()
{
  this->SetNumberOfInputPorts(0);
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
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(longitudes);
  output->GetCellData()->AddArray(latitudes);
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
}

#include "vtkPlanetShorelineReader.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

vtkStandardNewMacro(vtkPlanetShorelineReader);

namespace
{
constexpr double kDegree = 3.14159265358979323846 / 180.0;

/// Longitude and latitude from "lon lat[ ...]"; false when the line is not that.
bool ParsePoint(const std::string& line, double& lon, double& lat)
{
  const char* p = line.c_str();
  char* end = nullptr;
  lon = std::strtod(p, &end);
  if (end == p)
  {
    return false;
  }
  p = end;
  lat = std::strtod(p, &end);
  return end != p && std::isfinite(lon) && std::isfinite(lat) && std::abs(lat) <= 90.0;
}
} // namespace

//------------------------------------------------------------------------------
vtkPlanetShorelineReader::vtkPlanetShorelineReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPlanetShorelineReader::~vtkPlanetShorelineReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkPlanetShorelineReader::RequestData(vtkInformation*, vtkInformationVector**,
                                          vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SkippedLines = 0;
  std::ifstream in(this->FileName ? this->FileName : "");
  if (!this->FileName || !in)
  {
    vtkErrorMacro("Cannot open the shoreline file " << (this->FileName ? this->FileName : "(none)"));
    return 1;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdList> segment;
  auto closeSegment = [&]()
  {
    if (segment->GetNumberOfIds() > 1)
    {
      lines->InsertNextCell(segment);
    }
    segment->Reset();
  };
  std::string line;
  vtkIdType number = 0, firstSkipped = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#')
    {
      continue;
    }
    if (line[start] == '>')
    {
      closeSegment();
      continue;
    }
    double lon = 0.0, lat = 0.0;
    if (!ParsePoint(line.substr(start), lon, lat))
    {
      firstSkipped = this->SkippedLines++ == 0 ? number : firstSkipped;
      continue;
    }
    const double a = (lon - this->LongitudeAtX) * kDegree, b = lat * kDegree;
    segment->InsertNextId(points->InsertNextPoint(this->Radius * std::cos(b) * std::cos(a),
                                                  this->Radius * std::cos(b) * std::sin(a),
                                                  this->Radius * std::sin(b)));
  }
  closeSegment();
  if (points->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("No longitude and latitude in " << this->FileName << " (" << number
                                                    << " lines read)");
    return 1;
  }
  if (this->SkippedLines > 0)
  {
    vtkWarningMacro(<< this->SkippedLines << " lines of " << this->FileName
                    << " are not a longitude and a latitude and were skipped (the first: line "
                    << firstSkipped << ")");
  }
  output->SetPoints(points);
  output->SetLines(lines);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPlanetShorelineReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "LongitudeAtX: " << this->LongitudeAtX << "\n";
  os << indent << "SkippedLines: " << this->SkippedLines << "\n";
}

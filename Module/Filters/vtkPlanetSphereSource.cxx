#include "vtkPlanetSphereSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPlanetSphereSource);

namespace
{
constexpr double kPi = 3.14159265358979323846;
}

//------------------------------------------------------------------------------
vtkPlanetSphereSource::vtkPlanetSphereSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkPlanetSphereSource::RequestInformation(vtkInformation*, vtkInformationVector**,
                                              vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPlanetSphereSource::RequestData(vtkInformation*, vtkInformationVector**,
                                       vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  const int piece = std::max(0, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()));
  const int pieces = std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  const int ghosts = std::max(0, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()));
  const int n = this->Resolution, columns = 2 * n;
  // This piece's latitude bands (south to north), and those with its ghosts.
  const int own0 = static_cast<int>(static_cast<long long>(piece) * n / pieces);
  const int own1 = static_cast<int>(static_cast<long long>(piece + 1) * n / pieces);
  if (own0 >= own1)
  {
    return 1; // more pieces than bands: this one is empty
  }
  const int band0 = pieces > 1 ? std::max(0, own0 - ghosts) : own0;
  const int band1 = pieces > 1 ? std::min(n, own1 + ghosts) : own1;

  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals, uv;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  uv->SetName("TextureCoordinates");
  uv->SetNumberOfComponents(2);
  const int rows = band1 - band0 + 1;
  points->SetNumberOfPoints(static_cast<vtkIdType>(rows) * (columns + 1));
  normals->SetNumberOfTuples(points->GetNumberOfPoints());
  uv->SetNumberOfTuples(points->GetNumberOfPoints());
  for (int r = 0; r < rows; ++r)
  {
    const int j = band0 + r;
    const double lat = -0.5 * kPi + kPi * j / n;
    for (int i = 0; i <= columns; ++i)
    {
      const double lon = 2.0 * kPi * i / columns;
      const double d[3] = { std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
        std::sin(lat) };
      const vtkIdType id = static_cast<vtkIdType>(r) * (columns + 1) + i;
      points->SetPoint(id, this->Center[0] + this->Radius * d[0],
                       this->Center[1] + this->Radius * d[1], this->Center[2] + this->Radius * d[2]);
      normals->SetTuple(id, d);
      uv->SetTuple2(id, static_cast<double>(i) / columns, static_cast<double>(j) / n);
    }
  }
  // Triangles: one per quad in the pole bands, two elsewhere.
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  std::vector<unsigned char> pointOwned(points->GetNumberOfPoints(), 0);
  auto at = [columns](int r, int i) { return static_cast<vtkIdType>(r) * (columns + 1) + i; };
  for (int r = 0; r + 1 < rows; ++r)
  {
    const int j = band0 + r;
    const bool ghost = j < own0 || j >= own1;
    const unsigned char flag = ghost ? vtkDataSetAttributes::DUPLICATECELL : 0;
    for (int i = 0; i < columns; ++i)
    {
      const vtkIdType a = at(r, i), b = at(r, i + 1), c = at(r + 1, i + 1), d = at(r + 1, i);
      // East along u, north along v: (a, b, c) turns outward.
      std::vector<std::array<vtkIdType, 3>> cells;
      if (j == 0)
      {
        cells.push_back({ a, c, d }); // a is the south pole
      }
      else if (j + 1 == n)
      {
        cells.push_back({ a, b, d }); // d is the north pole
      }
      else
      {
        cells.push_back({ a, b, c });
        cells.push_back({ a, c, d });
      }
      for (const auto& t : cells)
      {
        triangles->InsertNextCell(3, t.data());
        cellGhosts->InsertNextValue(flag);
        for (vtkIdType p : t)
        {
          pointOwned[p] |= !ghost;
        }
      }
    }
  }
  // Only the points a triangle uses (each pole's last column is none's).
  std::vector<vtkIdType> newId(points->GetNumberOfPoints(), -1);
  vtkNew<vtkPoints> usedPoints;
  vtkNew<vtkFloatArray> usedNormals, usedUV;
  usedNormals->SetName("Normals");
  usedNormals->SetNumberOfComponents(3);
  usedUV->SetName("TextureCoordinates");
  usedUV->SetNumberOfComponents(2);
  vtkNew<vtkUnsignedCharArray> pointGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkCellArray> cells;
  const vtkIdType* ids = nullptr;
  vtkIdType count = 0;
  for (triangles->InitTraversal(); triangles->GetNextCell(count, ids);)
  {
    vtkIdType corners[3];
    for (vtkIdType k = 0; k < count; ++k)
    {
      vtkIdType& id = newId[ids[k]];
      if (id < 0)
      {
        id = usedPoints->InsertNextPoint(points->GetPoint(ids[k]));
        usedNormals->InsertNextTuple(normals->GetTuple(ids[k]));
        usedUV->InsertNextTuple(uv->GetTuple(ids[k]));
        pointGhosts->InsertNextValue(pointOwned[ids[k]] ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
      }
      corners[k] = id;
    }
    cells->InsertNextCell(count, corners);
  }
  output->SetPoints(usedPoints);
  output->SetPolys(cells);
  output->GetPointData()->SetNormals(usedNormals);
  output->GetPointData()->SetTCoords(usedUV);
  if (pieces > 1 && ghosts > 0)
  {
    output->GetPointData()->AddArray(pointGhosts);
    output->GetCellData()->AddArray(cellGhosts);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPlanetSphereSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")\n";
}

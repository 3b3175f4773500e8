#include "vtkTangentSpaceFilter.h"

#include "PlanetFrameBuilder.h"
#include "PlanetSeamCutter.h"
#include "PlanetTriangleList.h"
#include "PlanetZeroedMemory.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTangentSpaceFilter);

namespace
{
using namespace planetshading; // the filter's private units
using glm::dvec2;
using glm::dvec3;

/// Float or double AOS array, or a double copy of any other array.
vtkSmartPointer<vtkDataArray> AsReal(vtkDataArray* a)
{
  if (!a || vtkFloatArray::SafeDownCast(a) || vtkDoubleArray::SafeDownCast(a))
  {
    return a;
  }
  auto copy = vtkSmartPointer<vtkDoubleArray>::New();
  copy->DeepCopy(a);
  return copy;
}

/// Calls f with the typed pointer of a float or double array (float* null
/// for no array).
template <typename F>
void WithRealPointer(vtkDataArray* a, F&& f)
{
  if (auto* d = vtkDoubleArray::SafeDownCast(a))
  {
    f(static_cast<const double*>(d->GetPointer(0)));
  }
  else if (auto* fl = vtkFloatArray::SafeDownCast(a))
  {
    f(static_cast<const float*>(fl->GetPointer(0)));
  }
  else
  {
    f(static_cast<const float*>(nullptr));
  }
}

/// VTK's arrays report a failed allocation with an error and stay short.
void ThrowIfShort(vtkPointData* pd, vtkIdType tuples)
{
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = pd->GetAbstractArray(i);
    if (a->GetSize() < tuples * a->GetNumberOfComponents())
    {
      throw AllocationError(std::size_t(tuples) * a->GetNumberOfComponents() *
                            a->GetDataTypeSize());
    }
  }
}

/// Copies each cell, replacing the points of mirrored faces by their copies.
template <typename Builder>
vtkSmartPointer<vtkCellArray> RemapCells(vtkCellArray* cells, vtkIdType firstFace, const Builder& b)
{
  auto out = vtkSmartPointer<vtkCellArray>::New();
  out->AllocateExact(cells->GetNumberOfCells(), cells->GetNumberOfConnectivityIds());
  std::vector<vtkIdType> ids;
  vtkIdType npts;
  const vtkIdType* pts;
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType face = firstFace;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++face)
  {
    it->GetCurrentCell(npts, pts);
    ids.assign(pts, pts + npts);
    if (b.IsMirroredFace(face))
    {
      for (vtkIdType& id : ids)
      {
        id = b.CopyOf(id) >= 0 ? b.CopyOf(id) : id;
      }
    }
    out->InsertNextCell(npts, ids.data());
  }
  return out;
}

vtkSmartPointer<vtkFloatArray> NamedFloatArray(const char* name, int nc)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(nc);
  return a;
}

/// Gives `a` n tuples in `values`, which it then owns (freed with FreeZeroed).
void AdoptValues(vtkFloatArray* a, vtkIdType n, float* values)
{
  a->SetArray(values, a->GetNumberOfComponents() * n, /*save=*/0,
              vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  a->SetArrayFreeFunction(FreeZeroed);
}

vtkSmartPointer<vtkFloatArray> MakeFloatArray(const char* name, int nc, vtkIdType n)
{
  auto a = NamedFloatArray(name, nc);
  AdoptValues(a, n,
              static_cast<float*>(AllocateZeroed(std::max<vtkIdType>(nc * n, 1) * sizeof(float))));
  return a;
}

struct Options
{
  int Weighting;
  bool Split, Weld, Handedness, Binormals;
  std::function<void(double)> Progress; // the filter's UpdateProgress
  planetshading::SeamCheck Seams;       // when the seams are not cut yet
};

/// Runs the builder and fills the output; returns the error message, empty on
/// success, and the counts. With opt.Seams.On, stops when the sums find seams
/// that may need cutting (seamsToCut), the output untouched.
template <typename PT, typename UT, typename NT>
std::string ComputeFrames(const Options& opt, vtkPolyData* input, vtkPolyData* output,
                          const TriangleList& tris, const PT* points, const UT* uv, int uvStride,
                          const NT* normals, Counts& counts, bool& seamsToCut)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();

  TangentSpaceBuilder<PT, UT, NT> b(points, uv, uvStride, normals, numPoints, tris, opt.Weighting);
  b.SetFindWeldCandidates(opt.Weld);
  b.Accumulate(opt.Seams);
  seamsToCut = b.StoppedForSeams() || planetshading::HasPoleToCut(b.PoleTrianglesFound());
  if (seamsToCut)
  {
    return std::string();
  }
  if (opt.Split && b.HasMirroredPoints())
  {
    // Rare: mirrored uv. Split those points, then sum again with the copies.
    b.SplitMirroredPoints();
    b.Accumulate();
  }
  opt.Progress(0.6); // the triangle pass is most of the work
  counts = b.GetCounts();
  if (b.UsedTriangles() == 0)
  {
    std::ostringstream msg;
    msg << "None of the " << tris.Count << " triangles has usable texture coordinates ("
        << counts.NonFinite << " with NaN/Inf values, the others with "
        << "zero area or a zero uv determinant): no tangent is defined.";
    return msg.str();
  }
  if (opt.Weld)
  {
    b.FindCoincidentPoints();
    if (!normals)
    {
      b.WeldNormals();
    }
  }
  b.ComputeNormals();
  opt.Progress(0.75);
  if (opt.Weld)
  {
    b.WeldTangents();
  }
  const vtkIdType numOut = b.NumberOfOutputPoints();
  const int tangentComponents = opt.Handedness ? 4 : 3;
  auto outNormals = MakeFloatArray("Normals", 3, normals ? 0 : numOut);
  auto tangents = NamedFloatArray("Tangents", tangentComponents);
  auto binormals = NamedFloatArray("Binormals", 3);
  b.ComputeTangents(
    { tangentComponents, opt.Binormals, normals ? nullptr : outNormals->GetPointer(0) });
  b.RepairTangents();
  const auto written = b.WriteFrames();
  AdoptValues(tangents, numOut, written.Tangents);
  if (written.Binormals)
  {
    AdoptValues(binormals, numOut, written.Binormals);
  }
  opt.Progress(0.95);

  // Output: the input as it is, plus split copies, plus the frame arrays.
  if (numOut == numPoints)
  {
    output->ShallowCopy(input);
  }
  else
  {
    vtkPoints* inPoints = input->GetPoints();
    vtkNew<vtkPoints> outPoints;
    outPoints->SetDataType(inPoints->GetDataType());
    if (!outPoints->GetData()->Allocate(3 * numOut))
    {
      throw AllocationError(std::size_t(numOut) * 3 * outPoints->GetData()->GetDataTypeSize());
    }
    outPoints->SetNumberOfPoints(numOut);
    vtkPointData* outPD = output->GetPointData();
    outPD->CopyAllocate(input->GetPointData(), numOut);
    ThrowIfShort(outPD, numOut);
    for (vtkIdType v = 0; v < numOut; ++v)
    {
      outPoints->SetPoint(v, inPoints->GetPoint(b.SourceOf(v)));
      outPD->CopyData(input->GetPointData(), b.SourceOf(v), v);
    }
    output->SetPoints(outPoints);
    output->SetVerts(input->GetVerts());
    output->SetLines(input->GetLines());
    output->SetPolys(RemapCells(input->GetPolys(), 0, b));
    output->SetStrips(RemapCells(input->GetStrips(), input->GetNumberOfPolys(), b));
    output->GetCellData()->PassData(input->GetCellData());
    output->GetFieldData()->PassData(input->GetFieldData());
  }

  if (tangentComponents == 3)
  {
    output->GetPointData()->SetTangents(tangents);
  }
  else
  {
    // vtkDataSetAttributes accepts only 3-component TANGENTS.
    output->GetPointData()->AddArray(tangents);
  }
  if (opt.Binormals)
  {
    output->GetPointData()->AddArray(binormals);
  }
  if (!normals)
  {
    output->GetPointData()->SetNormals(outNormals);
  }
  counts = b.GetCounts();
  counts.RepairedNormals = b.CountRepairedNormals();
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkTangentSpaceFilter::vtkTangentSpaceFilter() = default;

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector* outputVector)
{
  // One ring of ghost cells more than downstream asks for: a point on a piece
  // boundary then sums all its triangles, as in a single-process run.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()));
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()));
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(),
              outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()) + 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (pieces > 1 && input->GetNumberOfPoints() == 0)
  {
    output->Initialize(); // an empty piece of distributed data: nothing to do, no error
    return 1;
  }
  planetshading::StartExecution(); // how the large buffers are taken (PlanetZeroedMemory.h)
  if (!this->ComputePiece(input, output))
  {
    return 0;
  }
  this->FinishPiece(
    input, output, pieces,
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()));
  if (this->RepairCountsInFieldData)
  {
    this->AddRepairCounts(output);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::FinishPiece(vtkPolyData* input, vtkPolyData* output, int pieces,
                                        int ghostLevels)
{
  if (input->GetCellGhostArray())
  {
    if (ghostLevels == 0)
    {
      output->RemoveGhostCells(); // and the points only they used; ghost points stay marked
    }
    return;
  }
  if (pieces > 1 && !this->ReportedMissingGhostCells)
  {
    this->ReportedMissingGhostCells = true;
    vtkWarningMacro(
      "Piece " << input->GetInformation()->Get(vtkDataObject::DATA_PIECE_NUMBER()) << " of "
               << pieces
               << " has no ghost cells: points on the boundary between pieces sum "
                  "only their own piece's triangles, so their frames may differ "
                  "from a single-process run. Generate one level of ghost cells "
                  "upstream (vtkGhostCellsGenerator, ParaView's Ghost Cells filter).");
  }
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::AddRepairCounts(vtkPolyData* output) const
{
  const std::pair<const char*, vtkIdType> counts[] = {
    { "SkippedTriangles", this->NumberOfSkippedTriangles },
    { "NonFiniteTriangles", this->NumberOfNonFiniteTriangles },
    { "PointsRepairedFromNeighbors", this->NumberOfPointsRepairedFromNeighbors },
    { "PointsWithDefaultTangent", this->NumberOfPointsWithDefaultTangent },
    { "RepairedNormals", this->NumberOfRepairedNormals },
    { "SplitPoints", this->NumberOfSplitPoints },
    { "WeldedPoints", this->NumberOfWeldedPoints },
    { "SeamCells", this->NumberOfSeamCells },
    { "SeamPoints", this->NumberOfSeamPoints },
    { "PolePoints", this->NumberOfPolePoints },
  };
  for (const auto& count : counts)
  {
    vtkNew<vtkIdTypeArray> array;
    array->SetName((std::string("TangentSpace") + count.first).c_str());
    array->InsertNextValue(count.second);
    output->GetFieldData()->AddArray(array);
  }
}

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::ComputePiece(vtkPolyData* input, vtkPolyData* output)
{
  this->NumberOfSkippedTriangles = this->NumberOfNonFiniteTriangles = 0;
  this->NumberOfPointsRepairedFromNeighbors = this->NumberOfPointsWithDefaultTangent = 0;
  this->NumberOfRepairedNormals = this->NumberOfSplitPoints = this->NumberOfWeldedPoints = 0;
  this->NumberOfSeamCells = this->NumberOfSeamPoints = this->NumberOfPolePoints = 0;
  output->Initialize();

  vtkPoints* inPoints = input->GetPoints();
  const vtkIdType numPoints = input->GetNumberOfPoints();
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  if (numPoints == 0 || !inPoints)
  {
    vtkErrorMacro("Input has no points: no tangents to compute.");
    return 0;
  }
  if (!tcoords || tcoords->GetNumberOfComponents() < 2)
  {
    vtkErrorMacro("Input has no point texture coordinates with 2 or 3 components ("
                  << (tcoords ? tcoords->GetNumberOfComponents() : 0)
                  << " found): tangents follow the uv mapping, so there is nothing to compute.");
    return 0;
  }
  vtkDataArray* inNormals = input->GetPointData()->GetNormals();
  if (inNormals && inNormals->GetNumberOfComponents() != 3)
  {
    vtkWarningMacro("Ignoring point normals with " << inNormals->GetNumberOfComponents()
                                                   << " components; computing them from faces.");
    inNormals = nullptr;
  }

  try
  {
    // Periodic seams and shared poles first: the frames then see a
    // continuous parametrisation (PlanetSeamCutter.h). Most meshes have
    // neither, and finding that out took the cutter a pass over every
    // triangle, a tenth of the run: for a mesh of triangles only the sums
    // check the seams on the way, and stop where the mesh may need cutting;
    // it is then cut, and the frames computed on the cut mesh.
    const bool checkInSums = this->CutPeriodicSeams && TriangleList::IsInputConnectivity(input);
    vtkSmartPointer<vtkPolyData> mesh = this->CutPeriodicSeams && !checkInSums
      ? this->CutSeams(input)
      : vtkSmartPointer<vtkPolyData>(input);
    this->UpdateProgress(0.05);
    auto compute = [&](bool checkSeams)
    {
      return this->ComputeOutput(mesh, output, mesh->GetPointData()->GetTCoords(),
                                 inNormals ? mesh->GetPointData()->GetNormals() : nullptr,
                                 checkSeams);
    };
    const int status = compute(checkInSums);
    if (status != SEAMS_TO_CUT)
    {
      return status;
    }
    mesh = this->CutSeams(input);
    return compute(false);
  }
  catch (const std::bad_alloc& e)
  {
    // Nothing partial: an empty output and a failed request.
    output->Initialize();
    const auto* sized = dynamic_cast<const AllocationError*>(&e);
    vtkErrorMacro("Out of memory: could not allocate "
                  << (sized ? std::to_string(sized->Bytes) + " bytes" : std::string("a buffer"))
                  << " for the tangent frames of " << numPoints << " points and "
                  << input->GetNumberOfCells() << " cells. The output is empty.");
    return 0;
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkTangentSpaceFilter::CutSeams(vtkPolyData* input)
{
  planetshading::SeamCounts seams;
  vtkSmartPointer<vtkPolyData> mesh =
    planetshading::CutPeriodicSeams(input, this->CutPeriodicSeamsInV, seams);
  this->NumberOfSeamCells = seams.SeamCells;
  this->NumberOfSeamPoints = seams.SeamPoints;
  this->NumberOfPolePoints = seams.PolePoints;
  if (seams.SeamStrips > 0)
  {
    vtkWarningMacro(<< seams.SeamStrips
                    << " triangle strips cross a periodic seam of the texture coordinates and "
                       "are not cut: their frames point the wrong way. Triangulate them first "
                       "(vtkTriangleFilter).");
  }
  return mesh;
}

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::ComputeOutput(vtkPolyData* input, vtkPolyData* output,
                                         vtkDataArray* tcoords, vtkDataArray* inNormals,
                                         bool checkSeams)
{
  TriangleList tris;
  tris.Build(input, /*inputConnectivity=*/checkSeams); // RequestData checked it
  if (tris.Count == 0)
  {
    vtkErrorMacro("Input has no polygons or triangle strips ("
                  << input->GetNumberOfVerts() << " verts, " << input->GetNumberOfLines()
                  << " lines): no surface to compute tangents on.");
    return 0;
  }
  this->UpdateProgress(0.1);

  const auto points = AsReal(input->GetPoints()->GetData());
  const auto uv = AsReal(tcoords);
  const auto normals = AsReal(inNormals);
  const Options opt{ this->Weighting,
                     this->SplitMirroredVertices,
                     this->WeldSeams,
                     this->TangentsWithHandedness,
                     this->ComputeBinormals,
                     [this](double progress) { this->UpdateProgress(progress); },
                     { checkSeams, this->CutPeriodicSeamsInV } };
  Counts counts;
  std::string error;
  bool seamsToCut = false;
  WithRealPointer(points,
                  [&](auto* p)
                  {
                    WithRealPointer(uv,
                                    [&](auto* t)
                                    {
                                      WithRealPointer(normals,
                                                      [&](auto* n)
                                                      {
                                                        error = ComputeFrames(
                                                          opt, input, output, tris, p, t,
                                                          uv->GetNumberOfComponents(), n, counts,
                                                          seamsToCut);
                                                      });
                                    });
                  });
  if (seamsToCut)
  {
    return SEAMS_TO_CUT;
  }
  this->NumberOfSkippedTriangles = counts.Skipped;
  this->NumberOfNonFiniteTriangles = counts.NonFinite;
  if (!error.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< error);
    return 0;
  }
  this->NumberOfPointsRepairedFromNeighbors = counts.FromNeighbors;
  this->NumberOfPointsWithDefaultTangent = counts.Default;
  this->NumberOfRepairedNormals = counts.RepairedNormals;
  this->NumberOfSplitPoints = counts.Split;
  this->NumberOfWeldedPoints = counts.Welded;
  this->ReportRepairs(output->GetNumberOfPoints(), tris.Count);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::ReportRepairs(vtkIdType numPoints, vtkIdType numTriangles)
{
  const vtkIdType repaired =
    this->NumberOfPointsRepairedFromNeighbors + this->NumberOfPointsWithDefaultTangent;
  std::ostringstream msg;
  msg << "Repaired the tangent frames of " << repaired << " of " << numPoints
      << " points: " << this->NumberOfPointsRepairedFromNeighbors
      << " took their neighbours' tangent and " << this->NumberOfPointsWithDefaultTangent
      << " (no usable neighbour) a default perpendicular to the normal; "
      << this->NumberOfRepairedNormals << " normals were unusable or missing and were replaced; "
      << this->NumberOfSkippedTriangles << " of " << numTriangles << " triangles were skipped ("
      << this->NumberOfNonFiniteTriangles
      << " with NaN/Inf positions, normals or texture coordinates, the others with zero area"
      << " or zero uv determinant).";
  // Repairs from neighbours are the expected handling of ordinary meshes (the
  // pole triangles of every uv sphere have no uv area): debug output only.
  const bool actionable = this->NumberOfNonFiniteTriangles > 0 ||
    this->NumberOfRepairedNormals > 0 || this->NumberOfPointsWithDefaultTangent > 0 ||
    4 * this->NumberOfSkippedTriangles > numTriangles;
  if (actionable)
  {
    vtkWarningMacro(<< msg.str());
  }
  else
  {
    vtkDebugMacro(<< msg.str());
  }
}
//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* weightings[] = { "Uniform", "Area", "Angle" };
  os << indent << "Weighting: " << weightings[this->Weighting] << "\n";
  os << indent << "SplitMirroredVertices: " << (this->SplitMirroredVertices ? "On" : "Off") << "\n";
  os << indent << "WeldSeams: " << (this->WeldSeams ? "On" : "Off") << "\n";
  os << indent << "TangentsWithHandedness: " << (this->TangentsWithHandedness ? "On" : "Off")
     << "\n";
  os << indent << "ComputeBinormals: " << (this->ComputeBinormals ? "On" : "Off") << "\n";
  os << indent << "CutPeriodicSeams: " << (this->CutPeriodicSeams ? "On" : "Off") << "\n";
  os << indent << "CutPeriodicSeamsInV: " << (this->CutPeriodicSeamsInV ? "On" : "Off") << "\n";
  os << indent << "RepairCountsInFieldData: " << (this->RepairCountsInFieldData ? "On" : "Off")
     << "\n";
  os << indent << "NumberOfSeamCells: " << this->NumberOfSeamCells << "\n";
  os << indent << "NumberOfSeamPoints: " << this->NumberOfSeamPoints << "\n";
  os << indent << "NumberOfPolePoints: " << this->NumberOfPolePoints << "\n";
  os << indent << "NumberOfSkippedTriangles: " << this->NumberOfSkippedTriangles << "\n";
  os << indent << "NumberOfNonFiniteTriangles: " << this->NumberOfNonFiniteTriangles << "\n";
  os << indent
     << "NumberOfPointsRepairedFromNeighbors: " << this->NumberOfPointsRepairedFromNeighbors
     << "\n";
  os << indent << "NumberOfPointsWithDefaultTangent: " << this->NumberOfPointsWithDefaultTangent
     << "\n";
  os << indent << "NumberOfRepairedNormals: " << this->NumberOfRepairedNormals << "\n";
  os << indent << "NumberOfSplitPoints: " << this->NumberOfSplitPoints << "\n";
  os << indent << "NumberOfWeldedPoints: " << this->NumberOfWeldedPoints << "\n";
}

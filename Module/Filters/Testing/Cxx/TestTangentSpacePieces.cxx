// vtkTangentSpaceFilter on distributed data, without MPI: the sphere is cut
// into pieces upstream (vtkExtractPolyDataPiece, as a parallel reader would
// hand them out), and each piece is computed alone. With the one ring of
// ghost cells the filter asks for, every point of every piece gets the frame
// of the single-piece run (1e-6 per component), the ghost cells are dropped,
// and the pieces together hold the whole mesh's cells. Without ghost cells
// the boundary points differ (which is why they are asked for) and the filter
// says so once. An empty piece is no error; the repair counts can ride in
// the field data.
#include "vtkTangentSpaceFilter.h"

#include "TangentTestUtilities.h"

#include "vtkCellData.h"
#include "vtkExtractPolyDataPiece.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureMapToSphere.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

namespace
{
using tangent_test::Check;
using Key = std::array<long long, 5>;
using Frame = std::array<double, 9>;

/// A point's position and uv, rounded to 1e-9: how the same point is found in two runs.
Key KeyOf(vtkPolyData* mesh, vtkIdType id)
{
  double p[3], uv[3] = { 0, 0, 0 };
  mesh->GetPoint(id, p);
  mesh->GetPointData()->GetTCoords()->GetTuple(id, uv);
  auto q = [](double v) { return static_cast<long long>(std::llround(v * 1e9)); };
  return { q(p[0]), q(p[1]), q(p[2]), q(uv[0]), q(uv[1]) };
}

Frame FrameOf(vtkPolyData* mesh, vtkIdType id)
{
  Frame f;
  vtkPointData* pd = mesh->GetPointData();
  pd->GetArray("Tangents")->GetTuple(id, f.data());
  pd->GetArray("Binormals")->GetTuple(id, f.data() + 3);
  pd->GetNormals()->GetTuple(id, f.data() + 6);
  return f;
}

/// The frames of the whole mesh by point key (points that share a key must agree).
std::map<Key, Frame> FramesByKey(vtkPolyData* mesh)
{
  std::map<Key, Frame> frames;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    frames[KeyOf(mesh, i)] = FrameOf(mesh, i);
  }
  return frames;
}

struct PieceResult
{
  vtkIdType Cells = 0, Points = 0, Unmatched = 0, GhostCells = 0;
  double WorstDifference = 0.0;
  bool Warned = false;
  std::string Warning;
};

/// Runs the filter on piece `piece` of `pieces` and compares it with the whole mesh.
PieceResult RunPiece(vtkAlgorithm* source, int piece, int pieces, bool ghosts,
                     const std::map<Key, Frame>& whole)
{
  vtkNew<vtkExtractPolyDataPiece> extract;
  extract->SetInputConnection(source->GetOutputPort());
  extract->SetCreateGhostCells(ghosts);
  vtkNew<vtkTangentSpaceFilter> filter;
  filter->SetInputConnection(extract->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> warnings;
  filter->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->UpdatePiece(piece, pieces, 0);
  vtkPolyData* out = filter->GetOutput();
  PieceResult r;
  r.Cells = out->GetNumberOfCells();
  r.Points = out->GetNumberOfPoints();
  r.Warned = warnings->GetWarning();
  r.Warning = warnings->GetWarningMessage();
  vtkUnsignedCharArray* ghost = out->GetCellGhostArray();
  for (vtkIdType c = 0; ghost && c < r.Cells; ++c)
  {
    r.GhostCells += ghost->GetValue(c) != 0;
  }
  for (vtkIdType i = 0; i < r.Points; ++i)
  {
    auto found = whole.find(KeyOf(out, i));
    if (found == whole.end())
    {
      ++r.Unmatched;
      continue;
    }
    const Frame f = FrameOf(out, i);
    for (int k = 0; k < 9; ++k)
    {
      r.WorstDifference = std::max(r.WorstDifference, std::abs(f[k] - found->second[k]));
    }
  }
  return r;
}
} // namespace

int TestTangentSpacePieces(int, char*[])
{
  // A longitude-mapped sphere with shared seam points (as ParaView's Sphere
  // and Texture Map to Sphere make it): the filter cuts the seam itself.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  sphere->SetRadius(1.0);
  vtkNew<vtkTextureMapToSphere> uv;
  uv->SetInputConnection(sphere->GetOutputPort());
  uv->AutomaticSphereGenerationOff(); // the centre of each piece would differ
  uv->SetCenter(0, 0, 0);
  uv->PreventSeamOff();
  vtkNew<vtkTangentSpaceFilter> serial;
  serial->SetInputConnection(uv->GetOutputPort());
  serial->Update();
  vtkPolyData* wholeMesh = serial->GetOutput();
  const auto whole = FramesByKey(wholeMesh);
  std::printf("whole: %lld cells, %lld points, %lld seam cells\n",
              static_cast<long long>(wholeMesh->GetNumberOfCells()),
              static_cast<long long>(wholeMesh->GetNumberOfPoints()),
              static_cast<long long>(serial->GetNumberOfSeamCells()));

  for (int pieces : { 2, 3, 5 })
  {
    vtkIdType cells = 0;
    double worst = 0.0;
    bool allMatched = true, noGhostLeft = true, quiet = true;
    for (int piece = 0; piece < pieces; ++piece)
    {
      const PieceResult r = RunPiece(uv, piece, pieces, true, whole);
      cells += r.Cells;
      worst = std::max(worst, r.WorstDifference);
      allMatched = allMatched && r.Unmatched == 0 && r.Points > 0;
      noGhostLeft = noGhostLeft && r.GhostCells == 0;
      quiet = quiet && !r.Warned;
    }
    std::printf("%d pieces with ghost cells: %lld cells in all, largest frame difference %.3g\n",
                pieces, static_cast<long long>(cells), worst);
    const std::string n = std::to_string(pieces) + " pieces: ";
    Check(allMatched, n + "every point of every piece is a point of the whole mesh");
    Check(worst <= 1e-6, n + "every frame equals the single-piece run within 1e-6");
    Check(cells == wholeMesh->GetNumberOfCells(),
          n + "the pieces together hold the mesh's cells once (ghost cells dropped)");
    Check(noGhostLeft, n + "no ghost cell is left in the output");
    Check(quiet, n + "no warning when ghost cells are there");
  }

  // Without ghost cells: boundary points see half their triangles; one warning.
  double worst = 0.0;
  bool warned = true;
  std::string warning;
  for (int piece = 0; piece < 2; ++piece)
  {
    const PieceResult r = RunPiece(uv, piece, 2, false, whole);
    worst = std::max(worst, r.WorstDifference);
    warned = warned && r.Warned;
    warning = r.Warning;
  }
  std::printf("2 pieces without ghost cells: largest frame difference %.3g\n  %s\n", worst,
              warning.c_str());
  Check(worst > 1e-3, "without ghost cells the boundary frames differ (the ghosts matter)");
  Check(warned && warning.find("has no ghost cells") != std::string::npos &&
          warning.find("of 2") != std::string::npos,
        "without ghost cells each piece's filter warns, naming the piece count");

  // An empty piece (a one-triangle mesh in two pieces) is no error.
  vtkNew<vtkPolyData> triangle;
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    vtkNew<vtkFloatArray> st;
    st->SetNumberOfComponents(2);
    const float stValues[] = { 0, 0, 1, 0, 0, 1 };
    for (int i = 0; i < 3; ++i)
    {
      st->InsertNextTuple(stValues + 2 * i);
    }
    vtkNew<vtkCellArray> polys;
    const vtkIdType ids[] = { 0, 1, 2 };
    polys->InsertNextCell(3, ids);
    triangle->SetPoints(points);
    triangle->SetPolys(polys);
    triangle->GetPointData()->SetTCoords(st);
  }
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkExtractPolyDataPiece> extract;
  extract->SetInputData(triangle);
  vtkNew<vtkTangentSpaceFilter> filter;
  filter->SetInputConnection(extract->GetOutputPort());
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->UpdatePiece(1, 2, 0);
  std::printf("empty piece: %lld points %s\n",
              static_cast<long long>(filter->GetOutput()->GetNumberOfPoints()),
              errors->GetErrorMessage().c_str());
  Check(!errors->GetError() && filter->GetOutput()->GetNumberOfPoints() == 0,
        "an empty piece gives an empty output and no error");
  filter->UpdatePiece(0, 2, 0);
  Check(filter->GetOutput()->GetNumberOfPoints() == 3, "... and the other piece has the triangle");

  // The repair counts in the field data.
  serial->RepairCountsInFieldDataOn();
  serial->Update();
  auto* seams = vtkIdTypeArray::SafeDownCast(
    serial->GetOutput()->GetFieldData()->GetArray("TangentSpaceSeamCells"));
  auto* poles = vtkIdTypeArray::SafeDownCast(
    serial->GetOutput()->GetFieldData()->GetArray("TangentSpacePolePoints"));
  Check(seams && poles && seams->GetValue(0) == serial->GetNumberOfSeamCells() &&
          poles->GetValue(0) == serial->GetNumberOfPolePoints() && seams->GetValue(0) > 0,
        "RepairCountsInFieldData: the counts ride in the field data");
  Check(serial->GetOutput()->GetFieldData()->GetNumberOfArrays() == 10,
        "ten counts, one array each");
  return tangent_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

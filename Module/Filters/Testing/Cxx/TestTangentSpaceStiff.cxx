// Stiff and extreme inputs: degenerate uv, zero-area triangles, tangents
// parallel to N, NaN/Inf, 1e-30 and 1e+30 coordinates, concave polygons, mixed
// cells, and inputs that cannot give tangents at all (error, empty output);
// and no warning on ordinary meshes (uv sphere, plane, torus).
#include "TangentTestUtilities.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkPlaneSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkTexturedSphereSource.h"

#include <limits>

using namespace tangent_test;

namespace
{
struct Run
{
  vtkNew<vtkTangentSpaceFilter> Filter;
  vtkNew<vtkTest::ErrorObserver> Observer;
  vtkNew<vtkTest::ErrorObserver> ExecutiveObserver;
  vtkPolyData* Output = nullptr;

  explicit Run(vtkPolyData* in, bool handedness = false)
  {
    Filter->AddObserver(vtkCommand::ErrorEvent, Observer);
    Filter->AddObserver(vtkCommand::WarningEvent, Observer);
    // The executive reports the failed request too; it is expected here.
    Filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ExecutiveObserver);
    Filter->SetTangentsWithHandedness(handedness);
    Filter->SetInputData(in);
    Filter->Update();
    Output = Filter->GetOutput();
  }
  bool Frames() const
  {
    return AllFiniteUnit(Output->GetPointData()->GetArray("Tangents")) &&
      AllFiniteUnit(Output->GetPointData()->GetArray("Binormals"));
  }
  std::string Messages() { return Observer->GetErrorMessage() + Observer->GetWarningMessage(); }
};

vtkSmartPointer<vtkPolyData> DoubleSphere(double scale)
{
  auto pd = TexturedSphere(32, 16);
  pd->GetPointData()->SetNormals(nullptr); // computed from faces: scale must not matter
  ScalePointsToDouble(pd, scale);
  return pd;
}

double MaxAngleBetween(vtkDataArray* a, vtkDataArray* b)
{
  double m = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    m = std::max(m, AngleDeg(Tuple(a, i), Tuple(b, i)));
  }
  return m;
}

void ExpectError(vtkPolyData* in, const std::string& fragment, const std::string& what)
{
  Run r(in);
  Check(r.Observer->GetError(), what + ": an error is reported");
  Check(r.Observer->GetErrorMessage().find(fragment) != std::string::npos,
        what + ": message mentions '" + fragment + "' (got: " + r.Observer->GetErrorMessage() +
          ")");
  Check(r.Output->GetNumberOfPoints() == 0 && r.Output->GetNumberOfCells() == 0,
        what + ": output is empty, not partial");
}
} // namespace

int TestTangentSpaceStiff(int, char*[])
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  // det = 0: one cell's uvs collapse to a point, another's are collinear. The
  // grid's other triangles keep every vertex framed.
  {
    auto grid = MakeGrid(4, 4);
    vtkDataArray* tc = grid->GetPointData()->GetTCoords();
    tc->SetTuple2(15, tc->GetComponent(14, 0), tc->GetComponent(14, 1)); // corner repeats
    Run r(grid);
    Check(r.Frames(), "repeated uv: finite unit frames");
    Check(r.Filter->GetNumberOfSkippedTriangles() >= 1, "repeated uv: triangle skipped");
    Check(r.Filter->GetNumberOfPointsWithDefaultTangent() == 0, "repeated uv: no default");
  }
  // A vertex touched only by det = 0 triangles takes its neighbours' tangent.
  {
    auto grid = MakeGrid(3, 3);
    vtkDataArray* tc = grid->GetPointData()->GetTCoords();
    tc->SetTuple2(8, tc->GetComponent(7, 0), tc->GetComponent(7, 1)); // corner 8 duplicates 7
    tc->SetTuple2(5, tc->GetComponent(7, 0), tc->GetComponent(7, 1));
    Run r(grid);
    Check(r.Frames(), "isolated by det=0: finite unit frames");
    Check(r.Filter->GetNumberOfPointsRepairedFromNeighbors() >= 1,
          "isolated by det=0: repaired from neighbours");
    Check(AngleDeg(Tuple(r.Output->GetPointData()->GetTangents(), 8), { 1, 0, 0 }) < 1e-6,
          "isolated by det=0: neighbours' tangent is +x");
    Check(r.Filter->GetNumberOfSkippedTriangles() == 3 &&
            r.Messages().find("3 of 8 triangles were skipped") != std::string::npos,
          "isolated by det=0: 3 of 8 triangles skipped, over a quarter: a warning counts them");
  }
  // Zero-area triangles (all three points on a line, distinct uv) contribute nothing.
  {
    auto grid = MakeGrid(3, 3);
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(grid->GetPolys());
    const vtkIdType sliver[3] = { 0, 1, 2 };
    polys->InsertNextCell(3, sliver);
    grid->SetPolys(polys);
    Run r(grid);
    Check(r.Frames(), "zero-area sliver: finite unit frames");
    Check(r.Filter->GetNumberOfSkippedTriangles() == 1, "zero-area sliver skipped");
    Check(AngleDeg(Tuple(r.Output->GetPointData()->GetTangents(), 1), { 1, 0, 0 }) < 1e-9,
          "zero-area sliver does not tilt the frame");
  }
  // T parallel to N: input normals along +x (the u direction) everywhere.
  {
    auto grid = MakeGrid(3, 3);
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    for (int i = 0; i < 9; ++i)
    {
      normals->InsertNextTuple3(1, 0, 0);
    }
    grid->GetPointData()->SetNormals(normals);
    Run r(grid);
    Check(r.Frames(), "T parallel to N: finite unit frames");
    Check(r.Filter->GetNumberOfPointsWithDefaultTangent() == 9, "T parallel to N: 9 defaults");
    vtkDataArray* t = r.Output->GetPointData()->GetTangents();
    Check(std::abs(Tuple(t, 0).x) < 1e-12, "default tangent is perpendicular to N");
  }
  // NaN / Inf in points, normals and tcoords.
  for (int where = 0; where < 3; ++where)
  {
    for (double bad : { nan, inf })
    {
      auto grid = MakeGrid(4, 4);
      vtkNew<vtkFloatArray> normals;
      normals->SetNumberOfComponents(3);
      for (int i = 0; i < 16; ++i)
      {
        normals->InsertNextTuple3(0, 0, 1);
      }
      grid->GetPointData()->SetNormals(normals);
      if (where == 0)
      {
        grid->GetPoints()->SetPoint(5, bad, 0.3, 0.0);
      }
      else if (where == 1)
      {
        normals->SetTuple3(5, 0, bad, 1);
      }
      else
      {
        grid->GetPointData()->GetTCoords()->SetComponent(5, 1, bad);
      }
      const std::string what = std::string(where == 0     ? "points"
                                             : where == 1 ? "normals"
                                                          : "tcoords") +
        (std::isnan(bad) ? " with NaN" : " with Inf");
      Run r(grid);
      Check(r.Frames(), what + ": finite unit frames everywhere");
      Check(r.Filter->GetNumberOfNonFiniteTriangles() == 6, what + ": 6 triangles skipped");
      Check(r.Messages().find("NaN/Inf") != std::string::npos, what + ": warning names NaN/Inf");
      Check(r.Output->GetPointData()->GetNormals() == normals.Get(), what + ": normals passed on");
      Check(AngleDeg(Tuple(r.Output->GetPointData()->GetTangents(), 10), { 1, 0, 0 }) < 1e-6,
            what + ": untouched vertices keep the exact frame");
    }
  }
  // All-zero normals: computed from faces for the frame; input array unchanged.
  {
    auto grid = MakeGrid(3, 3);
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    for (int i = 0; i < 9; ++i)
    {
      normals->InsertNextTuple3(0, 0, 0);
    }
    grid->GetPointData()->SetNormals(normals);
    Run r(grid, true);
    Check(r.Frames(), "zero normals: finite unit frames");
    Check(r.Filter->GetNumberOfRepairedNormals() == 9, "zero normals: 9 repaired");
    Check(Tuple(r.Output->GetPointData()->GetArray("Binormals"), 4).y == 1.0,
          "zero normals: frame from face normals");
  }
  // Scale: 1e-30 and 1e+30 give the scale-1 frames within 1e-6 degrees.
  {
    auto ref = DoubleSphere(1.0);
    Run r1(ref);
    for (double scale : { 1e-30, 1e+30 })
    {
      auto scaled = DoubleSphere(scale);
      Run rs(scaled);
      const double dt = MaxAngleBetween(r1.Output->GetPointData()->GetTangents(),
                                        rs.Output->GetPointData()->GetTangents());
      const double db = MaxAngleBetween(r1.Output->GetPointData()->GetArray("Binormals"),
                                        rs.Output->GetPointData()->GetArray("Binormals"));
      std::cout << "scale " << scale << ": max tangent change " << dt << " deg, binormal " << db
                << " deg\n";
      Check(rs.Frames(), "scaled sphere: finite unit frames");
      Check(dt < 1e-6 && db < 1e-6, "scaled sphere: same frames as at scale 1 within 1e-6 deg");
      Check(rs.Filter->GetNumberOfPointsWithDefaultTangent() ==
              r1.Filter->GetNumberOfPointsWithDefaultTangent(),
            "scaled sphere: same repairs as at scale 1");
    }
  }
  // Concave polygon (an L) and a polygon with a repeated point: exact frames.
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    vtkNew<vtkFloatArray> tc;
    tc->SetNumberOfComponents(2);
    const double L[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
    for (const auto& p : L)
    {
      pts->InsertNextPoint(p[0], p[1], 0);
      tc->InsertNextTuple2(p[0] / 2, p[1] / 2);
    }
    vtkNew<vtkCellArray> polys;
    const vtkIdType ell[6] = { 0, 1, 2, 3, 4, 5 };
    polys->InsertNextCell(6, ell);
    const vtkIdType repeated[5] = { 0, 1, 1, 2, 3 };
    polys->InsertNextCell(5, repeated);
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    pd->GetPointData()->SetTCoords(tc);
    Run r(pd);
    Check(r.Frames(), "concave polygon: finite unit frames");
    bool exact = true;
    for (vtkIdType i = 0; i < 6; ++i)
    {
      exact =
        exact && AngleDeg(Tuple(r.Output->GetPointData()->GetTangents(), i), { 1, 0, 0 }) < 1e-9;
    }
    Check(exact, "concave and repeated-point polygons: T = +x at every vertex");
    Check(r.Output->GetNumberOfPolys() == 2, "polygons kept as they were");
  }
  // Mixed verts, lines, polys: verts and lines passed through untouched.
  {
    auto grid = MakeGrid(3, 3);
    vtkNew<vtkCellArray> verts, lines;
    const vtkIdType v[2] = { 0, 4 };
    verts->InsertNextCell(2, v);
    const vtkIdType l[3] = { 0, 1, 2 };
    lines->InsertNextCell(3, l);
    grid->SetVerts(verts);
    grid->SetLines(lines);
    Run r(grid);
    Check(r.Frames(), "mixed cells: finite unit frames");
    Check(r.Output->GetVerts() == grid->GetVerts() && r.Output->GetLines() == grid->GetLines(),
          "verts and lines passed through");
    Check(r.Output->GetNumberOfCells() == grid->GetNumberOfCells(), "cell count kept");
  }
  // Nothing to compute: errors, empty output.
  {
    auto noTC = MakeGrid(3, 3);
    noTC->GetPointData()->SetTCoords(nullptr);
    ExpectError(noTC, "texture coordinates", "no tcoords");

    auto oneComp = MakeGrid(3, 3);
    vtkNew<vtkFloatArray> tc1;
    tc1->SetNumberOfComponents(1);
    tc1->SetNumberOfTuples(9);
    tc1->FillValue(0.5f);
    oneComp->GetPointData()->SetTCoords(tc1);
    ExpectError(oneComp, "1 found", "1-component tcoords");

    vtkNew<vtkPolyData> empty;
    ExpectError(empty, "no points", "empty polydata");

    auto noCells = MakeGrid(3, 3);
    noCells->SetPolys(nullptr);
    ExpectError(noCells, "no polygons", "points but no cells");

    auto onlyVertsAndLines = MakeGrid(3, 3);
    onlyVertsAndLines->SetPolys(nullptr);
    vtkNew<vtkCellArray> verts, lines;
    const vtkIdType v[3] = { 0, 1, 2 }, l[2] = { 3, 4 };
    verts->InsertNextCell(3, v);
    lines->InsertNextCell(2, l);
    onlyVertsAndLines->SetVerts(verts);
    onlyVertsAndLines->SetLines(lines);
    ExpectError(onlyVertsAndLines, "(1 verts, 1 lines)", "only verts and lines");

    auto flat = MakeGrid(3, 3);
    flat->GetPointData()->GetTCoords()->Fill(0.25);
    ExpectError(flat, "None of the 8 triangles", "det = 0 everywhere");
  }
  // Warnings only for what a user should act on: none on ordinary meshes.
  {
    vtkNew<vtkTexturedSphereSource> sphere; // VTK's default: 16 of 128 triangles at the poles
    sphere->Update();
    Run onSphere(sphere->GetOutput());
    Check(onSphere.Messages().empty() &&
            onSphere.Filter->GetNumberOfPointsRepairedFromNeighbors() == 2 &&
            onSphere.Filter->GetNumberOfSkippedTriangles() == 16,
          "default uv sphere: no warning; its 2 poles and 16 pole triangles counted");
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(4, 3);
    plane->Update();
    Run onPlane(plane->GetOutput());
    Check(onPlane.Messages().empty(), "plane: no warning");
    Run onTorus(MakeTorus(24, 12));
    Check(onTorus.Messages().empty() && onTorus.Frames(), "torus: no warning");
    // A quarter or more of the triangles without usable uv is worth a warning.
    auto half = MakeGrid(5, 5);
    vtkDataArray* tc = half->GetPointData()->GetTCoords();
    for (vtkIdType i = 0; i < 10; ++i) // the lower two rows collapse onto one uv
    {
      tc->SetTuple2(i, 0.5, 0.0);
    }
    Run onHalf(half);
    std::cout << "  " << onHalf.Filter->GetNumberOfSkippedTriangles() << " of 32 skipped\n";
    Check(onHalf.Messages().find(std::to_string(onHalf.Filter->GetNumberOfSkippedTriangles()) +
                                 " of 32 triangles were skipped") != std::string::npos,
          "many triangles without uv: a warning with the counts");
  }
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// A uv sphere against its analytic tangent dP/du = (-sin theta, cos theta, 0):
// every weighting mode within measured bounds, the seam fixed by WeldSeams,
// the poles finite, the result bit-identical with 1 and 2 threads, and
// progress reported along the way.
#include "TangentTestUtilities.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkSMPTools.h"
#include "vtkTexturedSphereSource.h"

#include <cstring>
#include <vector>

using namespace tangent_test;

namespace
{
struct SphereError
{
  double Mean = 0, Max = 0, SeamMax = 0;
};

/// Error of the output tangents against dP/du away from the poles (|z| <
/// 0.99 r, i.e. more than ~8 degrees of latitude from them); the seam column
/// (u = 0 or 1) separately.
SphereError Measure(vtkPolyData* out)
{
  SphereError e;
  vtkDataArray* t = out->GetPointData()->GetTangents();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const double* p = out->GetPoint(i);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (std::abs(p[2]) > 0.99 * r)
    {
      continue;
    }
    const double u = tc->GetComponent(i, 0);
    const double theta = 2.0 * M_PI * u;
    const double err = AngleDeg(Tuple(t, i), { -std::sin(theta), std::cos(theta), 0.0 });
    e.Mean += err;
    e.Max = std::max(e.Max, err);
    if (u == 0.0 || u == 1.0)
    {
      e.SeamMax = std::max(e.SeamMax, err);
    }
    ++n;
  }
  e.Mean /= n;
  return e;
}

vtkSmartPointer<vtkPolyData> Run(vtkPolyData* in, int weighting, bool weld)
{
  vtkNew<vtkTangentSpaceFilter> f;
  f->SetWeighting(weighting);
  f->SetWeldSeams(weld);
  f->SetInputData(in);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  auto* fa = vtkFloatArray::SafeDownCast(a);
  auto* fb = vtkFloatArray::SafeDownCast(b);
  return fa && fb && fa->GetNumberOfValues() == fb->GetNumberOfValues() &&
    std::memcmp(fa->GetPointer(0), fb->GetPointer(0), sizeof(float) * fa->GetNumberOfValues()) == 0;
}
} // namespace

int TestTangentSpaceSphere(int, char*[])
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(256);
  sphere->SetPhiResolution(128);
  sphere->Update();
  vtkPolyData* in = sphere->GetOutput();

  const char* names[] = { "Uniform", "Area", "Angle" };
  for (int w = vtkTangentSpaceFilter::UNIFORM; w <= vtkTangentSpaceFilter::ANGLE; ++w)
  {
    auto welded = Run(in, w, true);
    auto unwelded = Run(in, w, false);
    const SphereError ew = Measure(welded), eu = Measure(unwelded);
    std::cout << names[w] << ": welded mean " << ew.Mean << " max " << ew.Max << " seam "
              << ew.SeamMax << " deg; unwelded mean " << eu.Mean << " max " << eu.Max << " seam "
              << eu.SeamMax << " deg\n";
    const std::string m = names[w];
    Check(AllFiniteUnit(welded->GetPointData()->GetTangents()), m + ": finite unit tangents");
    Check(AllFiniteUnit(welded->GetPointData()->GetArray("Binormals")),
          m + ": finite unit binormals (poles included)");
    // Bounds from measured values (see the printed numbers), with margin:
    // the interior error is second order in the ring spacing.
    // Measured on 256x128: Uniform and Area mean 0.0068, max 0.038 deg; Angle
    // mean 1.5e-5, max 9.4e-5 deg (the error falls with the square of the
    // resolution; docs/benchmarks.md has 1024x512).
    const bool angle = w == vtkTangentSpaceFilter::ANGLE;
    Check(ew.Mean < (angle ? 5e-5 : 0.01), m + ": mean error within its measured bound");
    Check(ew.Max < (angle ? 3e-4 : 0.05), m + ": max error within its measured bound");
    Check(ew.SeamMax <= ew.Max && ew.SeamMax < (angle ? 1e-4 : 0.05),
          m + ": welded seam no worse than the interior");
    // Without welding the seam column sees one side only: ~180/256 deg.
    Check(eu.SeamMax > 0.3 && eu.SeamMax < 0.8, m + ": unwelded seam error is ~180/res deg");
  }

  // Poles: of the 2 x 257 pole points only the two whose triangles all have
  // zero area (u = 1 in the north, u = 0 in the south) need a repair.
  {
    vtkNew<vtkTangentSpaceFilter> f;
    f->SetInputData(in);
    f->Update();
    std::cout << "repaired from neighbours " << f->GetNumberOfPointsRepairedFromNeighbors()
              << ", default " << f->GetNumberOfPointsWithDefaultTangent() << ", welded "
              << f->GetNumberOfWeldedPoints() << ", skipped triangles "
              << f->GetNumberOfSkippedTriangles() << "\n";
    Check(f->GetNumberOfPointsRepairedFromNeighbors() == 2 &&
            f->GetNumberOfPointsWithDefaultTangent() == 0,
          "sphere: exactly the 2 pole points without a usable triangle are repaired");
    Check(f->GetNumberOfSkippedTriangles() == 2 * 256, "sphere: the 512 pole slivers skipped");
  }

  // Same bits with 1 and 2 threads.
  vtkSMPTools::Initialize(1);
  auto one = Run(in, vtkTangentSpaceFilter::ANGLE, true);
  vtkSMPTools::Initialize(2);
  auto two = Run(in, vtkTangentSpaceFilter::ANGLE, true);
  std::cout << "SMP backend " << vtkSMPTools::GetBackend() << ", threads "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << "\n";
  Check(SameBits(one->GetPointData()->GetTangents(), two->GetPointData()->GetTangents()),
        "tangents bit-identical with 1 and 2 threads");
  Check(SameBits(one->GetPointData()->GetArray("Binormals"),
                 two->GetPointData()->GetArray("Binormals")),
        "binormals bit-identical with 1 and 2 threads");

  // Progress: increasing values between the start and 1, not just the end.
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      static_cast<std::vector<double>*>(data)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  vtkNew<vtkTangentSpaceFilter> f;
  f->SetInputData(in);
  f->GlobalWarningDisplayOff();
  f->AddObserver(vtkCommand::ProgressEvent, onProgress);
  f->Update();
  int between = 0;
  bool increasing = true;
  for (std::size_t i = 0; i < progress.size(); ++i)
  {
    between += progress[i] > 0.0 && progress[i] < 1.0;
    increasing = increasing && (i == 0 || progress[i] >= progress[i - 1]);
  }
  std::cout << progress.size() << " progress events\n";
  Check(between >= 3 && increasing && !progress.empty() && progress.back() == 1.0,
        "progress events: at least 3 steps between 0 and 1, increasing, ending at 1");
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

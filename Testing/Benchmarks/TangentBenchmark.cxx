// TangentBenchmark: vtkTangentSpaceFilter's weighting modes against VTK 9.1's
// vtkPolyDataTangents in one run, on vtkTexturedSphereSource spheres and stiff
// cases. Prints a Markdown table: median time, million triangles per second,
// mean and max angular error against the analytic tangent dP/du (points more
// than ~8 degrees from the poles), NaN and zero-vector counts, peak memory.
//
// Usage: TangentBenchmark [--quick]   (--quick: small spheres, few repeats)
//        TangentBenchmark --fresh [PAIRS]  (first runs in fresh processes, paired
//        with vtkPolyDataTangents: what a pipeline sees once per mesh; default 8)
//        TangentBenchmark --coincident [REPEATS]  (the seam weld's coincident-point
//        search against vtkStaticPointLocator::MergePoints; default 7)
//        TangentBenchmark --phases [RUNS]  (the default mode's time per phase, from
//        the filter's progress events, in fresh processes; default 5)
//        TangentBenchmark --warm-phases [RUNS]  (the same in one process, warm,
//        alternating with vtkPolyDataTangents, then the fastest mode's; default 9)
#include "vtkTangentSpaceFilter.h"

#include "PlanetCoincidentPoints.h"
#include "PlanetTangentMath.h"
#include "TangentTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"
#include "vtkTexturedSphereSource.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{
struct Stats
{
  double MedianMs = 0, Mtris = 0, MeanErr = 0, MaxErr = 0;
  vtkIdType NaNs = 0, Zeros = 0;
  double PeakMiB = 0;
};

long ReadStatusKiB(const char* key)
{
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::atol(line.c_str() + std::strlen(key));
    }
  }
  return 0;
}

/// Peak resident memory above the current level while `run` executes
/// (Linux: writing 5 to clear_refs resets VmHWM); 0 when the run gave memory
/// back instead.
double PeakMiB(const std::function<void()>& run)
{
  {
    std::ofstream c("/proc/self/clear_refs");
    c << "5";
  }
  const long before = ReadStatusKiB("VmRSS:");
  run();
  return std::max(0L, ReadStatusKiB("VmHWM:") - before) / 1024.0;
}

vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  return tangent_test::TexturedSphere(theta, phi);
}

/// Scaled copy (double points) for the scale cases.
vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* in, double scale)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(in);
  tangent_test::ScalePointsToDouble(pd, scale);
  return pd;
}

/// Collapses the uv of every 7th triangle's third corner onto its first
/// (det = 0 triangles spread over the sphere).
vtkSmartPointer<vtkPolyData> WithZeroDeterminants(vtkPolyData* in)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(in);
  vtkDataArray* tc = pd->GetPointData()->GetTCoords();
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < pd->GetNumberOfPolys(); c += 7 * 41)
  {
    pd->GetCellPoints(c, npts, pts);
    tc->SetTuple(pts[2], tc->GetTuple(pts[0]));
  }
  return pd;
}

void Measure(vtkPolyData* out, bool analytic, Stats& s)
{
  vtkDataArray* t = out->GetPointData()->GetTangents();
  if (!t)
  {
    t = out->GetPointData()->GetArray("Tangents");
  }
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  double sum = 0;
  vtkIdType n = 0;
  s.MaxErr = 0;
  for (vtkIdType i = 0; t && i < out->GetNumberOfPoints(); ++i)
  {
    double v[4];
    t->GetTuple(i, v);
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    {
      ++s.NaNs;
      continue;
    }
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len < 0.5)
    {
      ++s.Zeros;
      continue;
    }
    const double* p = out->GetPoint(i);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (!analytic || std::abs(p[2]) > 0.99 * r)
    {
      continue;
    }
    const double th = 2.0 * M_PI * tc->GetComponent(i, 0);
    const double a[3] = { -std::sin(th), std::cos(th), 0.0 };
    const double cx = v[1] * a[2] - v[2] * a[1], cy = v[2] * a[0] - v[0] * a[2],
                 cz = v[0] * a[1] - v[1] * a[0];
    const double err =
      std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), v[0] * a[0] + v[1] * a[1] + v[2] * a[2]) *
      180.0 / M_PI;
    sum += err;
    s.MaxErr = std::max(s.MaxErr, err);
    ++n;
  }
  s.MeanErr = n ? sum / n : 0;
}

struct Method
{
  std::string Name;
  std::function<vtkSmartPointer<vtkPolyData>(vtkPolyData*)> Run;
};

vtkSmartPointer<vtkPolyData> RunOurs(vtkPolyData* in, int weighting, bool weld, bool split,
                                     bool cutSeams = true)
{
  vtkNew<vtkTangentSpaceFilter> f;
  f->SetCutPeriodicSeams(cutSeams);
  f->SetWeighting(weighting);
  f->SetWeldSeams(weld);
  f->SetSplitMirroredVertices(split);
  f->SetInputData(in);
  f->GlobalWarningDisplayOff(); // repairs are counted in the table instead
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

/// The seed's formula done plainly, as a same-run reference for what the
/// machine allows: per triangle the 2x2 solve in double, summed on the
/// corners, then per point Gram-Schmidt against the input normal. No checks
/// (NaN on degenerate uv), no weights, no welding, one thread, triangles only.
vtkSmartPointer<vtkPolyData> RunPlainSeed(vtkPolyData* in)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(in);
  const vtkIdType np = in->GetNumberOfPoints();
  vtkDataArray* points = in->GetPoints()->GetData();
  vtkDataArray* uv = in->GetPointData()->GetTCoords();
  vtkDataArray* normals = in->GetPointData()->GetNormals();
  std::vector<double> sum(3 * np, 0.0);
  vtkNew<vtkIdList> ids;
  auto it = vtk::TakeSmartPointer(in->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* c;
    it->GetCurrentCell(n, c);
    double p[3][3], t[3][2];
    for (int k = 0; k < 3; ++k)
    {
      points->GetTuple(c[k], p[k]);
      t[k][0] = uv->GetComponent(c[k], 0);
      t[k][1] = uv->GetComponent(c[k], 1);
    }
    const double du1 = t[1][0] - t[0][0], dv1 = t[1][1] - t[0][1];
    const double du2 = t[2][0] - t[0][0], dv2 = t[2][1] - t[0][1];
    const double inv = 1.0 / (du1 * dv2 - dv1 * du2);
    for (int k = 0; k < 3; ++k)
    {
      const double tk = (dv2 * (p[1][k] - p[0][k]) - dv1 * (p[2][k] - p[0][k])) * inv;
      for (int corner = 0; corner < 3; ++corner)
      {
        sum[3 * c[corner] + k] += tk;
      }
    }
  }
  vtkNew<vtkFloatArray> tangents;
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(3);
  tangents->SetNumberOfTuples(np);
  for (vtkIdType v = 0; v < np; ++v)
  {
    double nv[3];
    normals->GetTuple(v, nv);
    const double* s = &sum[3 * v];
    const double d = s[0] * nv[0] + s[1] * nv[1] + s[2] * nv[2];
    double g[3] = { s[0] - d * nv[0], s[1] - d * nv[1], s[2] - d * nv[2] };
    const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    tangents->SetTuple3(v, g[0] / l, g[1] / l, g[2] / l);
  }
  out->GetPointData()->SetTangents(tangents);
  return out;
}

/// A bare reference loop: `addTriangle(p, t, c, sum)` adds one triangle's
/// contributions (float points p and uv t, corners c) to the per-point sums,
/// then each point's sum is made perpendicular to its normal and normalised.
/// Raw float and 64-bit id pointers, into buffers allocated once outside the
/// timing (first-touch page faults would otherwise dominate on a virtual
/// machine). Float points, uv and normals and single-type triangles only;
/// other inputs return their input unchanged (no Tangents: counted as zero
/// vectors). Each instantiation keeps its own buffers.
template <typename AddTriangle>
vtkSmartPointer<vtkPolyData> RunBare(vtkPolyData* in, AddTriangle addTriangle)
{
  static std::vector<double> sum;
  static vtkSmartPointer<vtkFloatArray> tangents;
  auto* points = vtkFloatArray::SafeDownCast(in->GetPoints()->GetData());
  auto* uv = vtkFloatArray::SafeDownCast(in->GetPointData()->GetTCoords());
  auto* normals = vtkFloatArray::SafeDownCast(in->GetPointData()->GetNormals());
  vtkCellArray* polys = in->GetPolys();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(in);
  if (!points || !uv || !normals || !polys->IsStorage64Bit() || polys->IsHomogeneous() != 3)
  {
    return out;
  }
  const vtkIdType np = in->GetNumberOfPoints();
  if (!tangents || tangents->GetNumberOfTuples() != np)
  {
    sum.assign(3 * np, 0.0);
    tangents = vtkSmartPointer<vtkFloatArray>::New();
    tangents->SetName("Tangents");
    tangents->SetNumberOfComponents(3);
    tangents->SetNumberOfTuples(np);
    tangents->FillValue(0.0f);
  }
  std::fill(sum.begin(), sum.end(), 0.0);
  const float* p = points->GetPointer(0);
  const float* t = uv->GetPointer(0);
  const float* n = normals->GetPointer(0);
  const vtkTypeInt64* c = polys->GetConnectivityArray64()->GetPointer(0);
  const vtkIdType nt = polys->GetNumberOfCells();
  for (vtkIdType tri = 0; tri < nt; ++tri, c += 3)
  {
    addTriangle(p, t, c, sum.data());
  }
  float* o = tangents->GetPointer(0);
  for (vtkIdType v = 0; v < np; ++v)
  {
    const double* s = &sum[3 * v];
    const float* nv = n + 3 * v;
    const double d = s[0] * nv[0] + s[1] * nv[1] + s[2] * nv[2];
    const double g[3] = { s[0] - d * nv[0], s[1] - d * nv[1], s[2] - d * nv[2] };
    const double inv = 1.0 / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    o[3 * v] = static_cast<float>(g[0] * inv);
    o[3 * v + 1] = static_cast<float>(g[1] * inv);
    o[3 * v + 2] = static_cast<float>(g[2] * inv);
  }
  out->GetPointData()->SetTangents(tangents);
  return out;
}

/// A triangle's uv edges from corner 0, in double.
struct UvEdges
{
  double U1, V1, U2, V2;
  UvEdges(const float* t, const vtkTypeInt64* c)
    : U1(double(t[2 * c[1]]) - t[2 * c[0]])
    , V1(double(t[2 * c[1] + 1]) - t[2 * c[0] + 1])
    , U2(double(t[2 * c[2]]) - t[2 * c[0]])
    , V2(double(t[2 * c[2] + 1]) - t[2 * c[0] + 1])
  {
  }
};

/// The compute bound of the seed's maths: RunPlainSeed's formula in RunBare.
vtkSmartPointer<vtkPolyData> RunBareSeed(vtkPolyData* in)
{
  return RunBare(in,
                 [](const float* p, const float* t, const vtkTypeInt64* c, double* sum)
                 {
                   const UvEdges d(t, c);
                   const double du1 = d.U1, dv1 = d.V1, du2 = d.U2, dv2 = d.V2;
                   const double inv = 1.0 / (du1 * dv2 - dv1 * du2);
                   for (int k = 0; k < 3; ++k)
                   {
                     const double e1 = double(p[3 * c[1] + k]) - p[3 * c[0] + k];
                     const double e2 = double(p[3 * c[2] + k]) - p[3 * c[0] + k];
                     const double tk = (dv2 * e1 - dv1 * e2) * inv;
                     sum[3 * c[0] + k] += tk;
                     sum[3 * c[1] + k] += tk;
                     sum[3 * c[2] + k] += tk;
                   }
                 });
}

/// The default mode's per-triangle maths done bare, as the bound for that
/// mode: the tangent normalised and weighted by the corner angles (the
/// filter's own AnglesFromSinCos), in RunBare. No checks, no seams, no weld,
/// no handedness.
vtkSmartPointer<vtkPolyData> RunBareAngle(vtkPolyData* in)
{
  return RunBare(in,
                 [](const float* p, const float* t, const vtkTypeInt64* c, double* sum)
                 {
                   const UvEdges d(t, c);
                   const double du1 = d.U1, dv1 = d.V1, du2 = d.U2, dv2 = d.V2;
                   const double sign = du1 * dv2 - dv1 * du2 < 0 ? -1.0 : 1.0;
                   double e1[3], e2[3], tk[3];
                   for (int k = 0; k < 3; ++k)
                   {
                     e1[k] = double(p[3 * c[1] + k]) - p[3 * c[0] + k];
                     e2[k] = double(p[3 * c[2] + k]) - p[3 * c[0] + k];
                     tk[k] = (dv2 * e1[k] - dv1 * e2[k]) * sign;
                   }
                   const double cx = e1[1] * e2[2] - e1[2] * e2[1],
                                cy = e1[2] * e2[0] - e1[0] * e2[2],
                                cz = e1[0] * e2[1] - e1[1] * e2[0];
                   const double area2 = std::sqrt(cx * cx + cy * cy + cz * cz);
                   const double e11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
                   const double e12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
                   double w[3];
                   planetshading::AnglesFromSinCos(area2, e12, e11 - e12, w);
                   w[2] = std::max(0.0, M_PI - w[0] - w[1]);
                   const double inv =
                     1.0 / std::sqrt(tk[0] * tk[0] + tk[1] * tk[1] + tk[2] * tk[2]);
                   for (int corner = 0; corner < 3; ++corner)
                   {
                     const double s = w[corner] * inv;
                     for (int k = 0; k < 3; ++k)
                     {
                       sum[3 * c[corner] + k] += s * tk[k];
                     }
                   }
                 });
}

vtkSmartPointer<vtkPolyData> RunVTK(vtkPolyData* in)
{
  vtkNew<vtkPolyDataTangents> f;
  f->ComputePointTangentsOn();
  f->ComputeCellTangentsOff();
  f->SetInputData(in);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}
} // namespace

/// The benchmark's methods (the fresh-process mode picks from them by name).
std::vector<Method> Methods()
{
  return {
    { "ours Uniform, no weld/split/seam cut",
      [](vtkPolyData* p) { return RunOurs(p, 0, false, false, false); } },
    { "ours Uniform", [](vtkPolyData* p) { return RunOurs(p, 0, true, true); } },
    { "ours Area", [](vtkPolyData* p) { return RunOurs(p, 1, true, true); } },
    { "ours Angle (default)", [](vtkPolyData* p) { return RunOurs(p, 2, true, true); } },
    { "ours Angle, no seam cut", [](vtkPolyData* p) { return RunOurs(p, 2, true, true, false); } },
    { "ours Angle, no weld", [](vtkPolyData* p) { return RunOurs(p, 2, false, true); } },
    { "vtkPolyDataTangents", [](vtkPolyData* p) { return RunVTK(p); } },
    { "reference: plain seed formula, no checks", [](vtkPolyData* p) { return RunPlainSeed(p); } },
    { "reference: bare seed loop, raw pointers, buffers reused",
      [](vtkPolyData* p) { return RunBareSeed(p); } },
    { "reference: bare Angle-weighted loop, raw pointers, buffers reused",
      [](vtkPolyData* p) { return RunBareAngle(p); } },
  };
}

/// One timed run in this process: what a pipeline sees once per mesh, with
/// the first touch of fresh output arrays (VTK's filter pays it too).
int OneRun(const std::string& method, int threads, int theta, int phi)
{
  vtkObject::GlobalWarningDisplayOff();
  vtkSMPTools::Initialize(threads);
  auto mesh = Sphere(theta, phi);
  for (const Method& m : Methods())
  {
    if (m.Name == method)
    {
      const auto t0 = std::chrono::steady_clock::now();
      auto out = m.Run(mesh);
      const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%.3f %lld\n", ms, static_cast<long long>(out->GetNumberOfPoints()));
      return 0;
    }
  }
  std::fprintf(stderr, "no method '%s'\n", method.c_str());
  return 2;
}

/// Paired first runs in fresh processes (this program run again with
/// --one-run), ours and VTK's alternating, medians of `pairs` runs each.
int FreshProcesses(const char* self, int pairs)
{
  // The filter's large buffers come in huge pages where the kernel offers
  // them; the last row turns that off (PlanetZeroedMemory.h), side by side.
  struct Row
  {
    const char* Label;
    const char* Method;
    const char* Environment;
  };
  const Row ours[3] = {
    { "ours Angle (default)", "ours Angle (default)", "" },
    { "ours Uniform, no weld/split/seam cut", "ours Uniform, no weld/split/seam cut", "" },
    { "ours Angle (default), small pages", "ours Angle (default)", "PLANETSHADING_HUGE_PAGES=0 " },
  };
  std::printf("Fresh processes: one filter run per process on a new vtkTexturedSphereSource, "
              "%d paired runs, medians\n\n",
              pairs);
  std::printf("| sphere | threads | method | median ms | vtkPolyDataTangents median ms | "
              "VTK / ours (above 1: ours faster) | single-pair ratios min-max |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto run = [self](const std::string& environment, const std::string& method, int threads,
                    int theta, int phi)
  {
    const std::string command = environment + "'" + self + "' --one-run '" + method + "' " +
      std::to_string(threads) + " " + std::to_string(theta) + " " + std::to_string(phi);
    FILE* pipe = popen(command.c_str(), "r");
    double ms = -1.0;
    if (!pipe || std::fscanf(pipe, "%lf", &ms) != 1)
    {
      ms = -1.0;
    }
    if (pipe)
    {
      pclose(pipe);
    }
    return ms;
  };
  const int sizes[2][2] = { { 1024, 512 }, { 2048, 1024 } };
  for (const auto& size : sizes)
  {
    for (int threads : { 1, 2 })
    {
      for (const Row& row : ours)
      {
        std::vector<double> a, b, ratio;
        for (int i = 0; i < pairs; ++i)
        {
          const double vtk = run("", "vtkPolyDataTangents", threads, size[0], size[1]);
          const double mine = run(row.Environment, row.Method, threads, size[0], size[1]);
          if (vtk <= 0 || mine <= 0)
          {
            std::fprintf(stderr, "FAILED: a fresh run did not report its time\n");
            return 1;
          }
          a.push_back(mine);
          b.push_back(vtk);
          ratio.push_back(vtk / mine);
        }
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        std::sort(ratio.begin(), ratio.end());
        std::printf("| %dx%d | %d | %s | %.1f | %.1f | %.2f | %.2f-%.2f |\n", size[0], size[1],
                    threads, row.Label, a[a.size() / 2], b[b.size() / 2], ratio[ratio.size() / 2],
                    ratio.front(), ratio.back());
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

/// The filter's phases, as its progress events divide them
/// (vtkTangentSpaceFilter.cxx reports 0.05 after the seam cut (the seams are
/// checked in the sums for meshes of triangles), 0.1 after the
/// triangle list, 0.6 after the sums, 0.75 after the weld search and normals,
/// 0.95 after the tangents and repairs, 1 at the end).
const char* const kPhaseNames[] = { "seam cut",           "triangle list",
                                    "triangle sums",      "weld search + normals",
                                    "tangents + repairs", "output + report" };
constexpr int kPhases = 6;
const double kPhaseEnds[kPhases] = { 0.05, 0.1, 0.6, 0.75, 0.95, 1.0 };

/// One run of the filter on `mesh` in the default mode (or the fastest): the
/// phases' ms, then the total; empty when a progress event was missing.
std::vector<double> PhasedRun(vtkPolyData* mesh, bool fastest = false)
{
  struct Clock
  {
    std::chrono::steady_clock::time_point Start, At[kPhases];
    bool Seen[kPhases] = {};
  } clock;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&clock);
  progress->SetCallback(
    [](vtkObject*, unsigned long, void* data, void* call)
    {
      auto* c = static_cast<Clock*>(data);
      const double p = *static_cast<double*>(call);
      for (int i = 0; i < kPhases; ++i)
      {
        if (!c->Seen[i] && std::abs(p - kPhaseEnds[i]) < 1e-9)
        {
          c->Seen[i] = true;
          c->At[i] = std::chrono::steady_clock::now();
        }
      }
    });
  vtkNew<vtkTangentSpaceFilter> f;
  f->AddObserver(vtkCommand::ProgressEvent, progress);
  f->SetInputData(mesh);
  if (fastest) // the fastest mode: Uniform, no weld, split or seam cut
  {
    f->SetWeighting(vtkTangentSpaceFilter::UNIFORM);
    f->SetWeldSeams(false);
    f->SetSplitMirroredVertices(false);
    f->SetCutPeriodicSeams(false);
  }
  f->GlobalWarningDisplayOff();
  clock.Start = std::chrono::steady_clock::now();
  f->Update();
  const auto end = std::chrono::steady_clock::now();
  std::vector<double> ms;
  auto last = clock.Start;
  for (int i = 0; i < kPhases; ++i)
  {
    if (!clock.Seen[i])
    {
      std::fprintf(stderr, "no progress event at %g\n", kPhaseEnds[i]);
      return {};
    }
    ms.push_back(std::chrono::duration<double, std::milli>(clock.At[i] - last).count());
    last = clock.At[i];
  }
  ms.push_back(std::chrono::duration<double, std::milli>(end - clock.Start).count());
  return ms;
}

/// One default-mode run in this process: prints the phases' ms, then the
/// total, on one line.
int OnePhasedRun(int threads, int theta, int phi)
{
  vtkObject::GlobalWarningDisplayOff();
  vtkSMPTools::Initialize(threads);
  auto mesh = Sphere(theta, phi);
  const std::vector<double> ms = PhasedRun(mesh);
  if (ms.empty())
  {
    return 1;
  }
  for (double m : ms)
  {
    std::printf("%.3f ", m);
  }
  std::printf("\n");
  return 0;
}

/// The table head of the phase tables.
void PrintPhaseHeader()
{
  std::printf("| sphere | threads |");
  for (const char* name : kPhaseNames)
  {
    std::printf(" %s |", name);
  }
  std::printf(" total | vtkPolyDataTangents |\n|---|---|");
  for (int i = 0; i <= kPhases + 1; ++i)
  {
    std::printf("---|");
  }
  std::printf("\n");
}

/// One row of a phase table: the medians of each column.
void PrintPhaseRow(int theta, int phi, int threads, std::vector<std::vector<double>>& columns)
{
  std::printf("| %dx%d | %d |", theta, phi, threads);
  for (auto& column : columns)
  {
    std::sort(column.begin(), column.end());
    std::printf(" %.1f |", column[column.size() / 2]);
  }
  std::printf("\n");
  std::fflush(stdout);
}

/// The phases in one process after a first run of each (warm: malloc
/// recycles the buffers), the default mode, then the fastest, each
/// alternating with vtkPolyDataTangents, `repeats` runs each, medians: where
/// the filter spends what VTK's does not.
int WarmPhases(int repeats)
{
  vtkObject::GlobalWarningDisplayOff();
  for (bool fastest : { false, true })
  {
    std::printf("%sThe %s mode's phases (warm, one process, %d runs alternating with "
                "vtkPolyDataTangents, medians, ms)\n\n",
                fastest ? "\n" : "",
                fastest ? "fastest (Uniform, no weld, split or seam cut)" : "default", repeats);
    PrintPhaseHeader();
    const int sizes[2][2] = { { 1024, 512 }, { 2048, 1024 } };
    for (const auto& size : sizes)
    {
      auto mesh = Sphere(size[0], size[1]);
      for (int threads : { 1, 2 })
      {
        vtkSMPTools::Initialize(threads);
        std::vector<std::vector<double>> columns(kPhases + 2);
        for (int r = 0; r <= repeats; ++r) // run 0 warms up
        {
          const std::vector<double> ms = PhasedRun(mesh, fastest);
          const auto t0 = std::chrono::steady_clock::now();
          RunVTK(mesh);
          const double vtk =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
              .count();
          if (ms.empty())
          {
            return 1;
          }
          if (r == 0)
          {
            continue;
          }
          for (int i = 0; i <= kPhases; ++i)
          {
            columns[i].push_back(ms[i]);
          }
          columns[kPhases + 1].push_back(vtk);
        }
        PrintPhaseRow(size[0], size[1], threads, columns);
      }
    }
  }
  return 0;
}

/// Medians of the phases over `runs` fresh processes, with VTK's filter's
/// fresh run for scale.
int PhasesInFreshProcesses(const char* self, int runs)
{
  std::printf("The default mode's phases (fresh processes, %d runs, medians, ms)\n\n", runs);
  PrintPhaseHeader();
  auto read = [self](const std::string& args, int values, std::vector<double>& out)
  {
    FILE* pipe = popen((std::string("'") + self + "' " + args).c_str(), "r");
    out.assign(values, -1.0);
    bool ok = pipe != nullptr;
    for (int i = 0; ok && i < values; ++i)
    {
      ok = std::fscanf(pipe, "%lf", &out[i]) == 1;
    }
    if (pipe)
    {
      ok = pclose(pipe) == 0 && ok;
    }
    return ok;
  };
  const int sizes[2][2] = { { 1024, 512 }, { 2048, 1024 } };
  for (const auto& size : sizes)
  {
    for (int threads : { 1, 2 })
    {
      const std::string where =
        std::to_string(threads) + " " + std::to_string(size[0]) + " " + std::to_string(size[1]);
      std::vector<std::vector<double>> columns(kPhases + 2);
      for (int r = 0; r < runs; ++r)
      {
        std::vector<double> phases, vtk;
        if (!read("--one-phased-run " + where, kPhases + 1, phases) ||
            !read("--one-run 'vtkPolyDataTangents' " + where, 1, vtk))
        {
          std::fprintf(stderr, "FAILED: a fresh run did not report its times\n");
          return 1;
        }
        for (int i = 0; i <= kPhases; ++i)
        {
          columns[i].push_back(phases[i]);
        }
        columns[kPhases + 1].push_back(vtk[0]);
      }
      PrintPhaseRow(size[0], size[1], threads, columns);
    }
  }
  return 0;
}

/// The seam weld's coincident-point search (the filter's own, a grid hash)
/// against vtkStaticPointLocator (BuildLocator + MergePoints, threaded in VTK
/// 9.1) at the filter's tolerance, on the points of uv spheres: median times and
/// how many points each merges into an earlier one.
int CompareCoincidentSearch(int repeats)
{
  constexpr double kRelative = 1e-7; // vtkTangentSpaceFilter's kWeldPositionRelative
  std::printf("| sphere | points | method | threads | median ms | points merged |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int theta : { 1024, 2048 })
  {
    auto mesh = Sphere(theta, theta / 2);
    vtkPoints* points = mesh->GetPoints();
    const vtkIdType n = points->GetNumberOfPoints();
    const float* xyz = vtkFloatArray::SafeDownCast(points->GetData())->GetPointer(0);
    const double tol = kRelative * mesh->GetLength(); // the bounding-box diagonal
    for (int threads : { 1, 2 })
    {
      vtkSMPTools::Initialize(threads);
      auto time = [repeats](const std::function<vtkIdType()>& run, vtkIdType& merged)
      {
        std::vector<double> ms;
        for (int r = 0; r < repeats; ++r)
        {
          const auto t0 = std::chrono::steady_clock::now();
          merged = run();
          ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
              .count());
        }
        std::sort(ms.begin(), ms.end());
        return ms[ms.size() / 2];
      };
      vtkIdType oursMerged = 0, vtkMerged = 0;
      const double ours = time(
        [&]
        {
          vtkIdType merged = 0;
          for (const auto& group :
               planetshading::FindCoincidentPoints(xyz, n, std::vector<vtkIdType>(), kRelative))
          {
            merged += static_cast<vtkIdType>(group.size()) - 1;
          }
          return merged;
        },
        oursMerged);
      const double vtk = time(
        [&]
        {
          vtkNew<vtkStaticPointLocator> locator;
          locator->SetDataSet(mesh);
          locator->BuildLocator();
          std::vector<vtkIdType> map(n);
          locator->MergePoints(tol, map.data());
          vtkIdType merged = 0;
          for (vtkIdType i = 0; i < n; ++i)
          {
            merged += map[i] != i;
          }
          return merged;
        },
        vtkMerged);
      const std::string name = std::to_string(theta) + "x" + std::to_string(theta / 2);
      std::printf("| %s | %lld | ours: grid hash | %d | %.1f | %lld |\n", name.c_str(),
                  static_cast<long long>(n), threads, ours, static_cast<long long>(oursMerged));
      std::printf("| %s | %lld | vtkStaticPointLocator::MergePoints | %d | %.1f | %lld |\n",
                  name.c_str(), static_cast<long long>(n), threads, vtk,
                  static_cast<long long>(vtkMerged));
      std::fflush(stdout);
    }
  }
  return 0;
}

int main(int argc, char* argv[])
{
  if (argc >= 2 && std::strcmp(argv[1], "--coincident") == 0)
  {
    vtkObject::GlobalWarningDisplayOff();
    return CompareCoincidentSearch(argc >= 3 ? std::max(1, std::atoi(argv[2])) : 7);
  }
  if (argc == 6 && std::strcmp(argv[1], "--one-run") == 0)
  {
    return OneRun(argv[2], std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
  }
  if (argc == 5 && std::strcmp(argv[1], "--one-phased-run") == 0)
  {
    return OnePhasedRun(std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]));
  }
  if (argc >= 2 && std::strcmp(argv[1], "--phases") == 0)
  {
    return PhasesInFreshProcesses(argv[0], argc >= 3 ? std::max(1, std::atoi(argv[2])) : 5);
  }
  if (argc >= 2 && std::strcmp(argv[1], "--warm-phases") == 0)
  {
    return WarmPhases(argc >= 3 ? std::max(1, std::atoi(argv[2])) : 9);
  }
  if (argc >= 2 && std::strcmp(argv[1], "--fresh") == 0)
  {
    return FreshProcesses(argv[0], argc >= 3 ? std::max(1, std::atoi(argv[2])) : 8);
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  vtkObject::GlobalWarningDisplayOff();
  const std::vector<Method> methods = Methods();

  struct Case
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Mesh;
    bool Analytic;
    int Repeats;
    bool Large = false;       // only the default mode and VTK's, 2 threads
    bool DefaultOnly = false; // only the default mode and VTK's
  };
  std::vector<Case> cases;
  if (quick)
  {
    cases.push_back({ "sphere 256x128", Sphere(256, 128), true, 3 });
  }
  else
  {
    cases.push_back({ "sphere 256x128", Sphere(256, 128), true, 11 });
    cases.push_back({ "sphere 1024x512", Sphere(1024, 512), true, 7 });
    cases.push_back({ "sphere 2048x1024", Sphere(2048, 1024), true, 5 });
    // Seams to cut (vtkSphereSource + vtkTextureMapToSphere): u is not the
    // analytic longitude's direction everywhere, so no error columns.
    cases.push_back({ "seams cut: vtkSphereSource 1024x512 + vtkTextureMapToSphere",
                      tangent_test::MappedSphere(1024, 512, false), false, 5, false, true });
  }
  auto stiffBase = Sphere(256, 128);
  cases.push_back({ "stiff: det=0 triangles", WithZeroDeterminants(stiffBase), false, 3 });
  cases.push_back({ "stiff: scale 1e-20", Scaled(stiffBase, 1e-20), true, 3 });
  cases.push_back({ "stiff: scale 1e+20", Scaled(stiffBase, 1e20), true, 3 });
  if (!quick)
  {
    cases.push_back({ "sphere 4096x2048 (16.8M triangles)", Sphere(4096, 2048), true, 1, true });
  }

  std::printf("| case | method | threads | median ms | Mtri/s | mean err deg | max err deg | "
              "NaN | zero | peak MiB | bytes/tri |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases)
  {
    const double ntri = static_cast<double>(c.Mesh->GetNumberOfPolys());
    for (const Method& m : methods)
    {
      if ((c.Large || c.DefaultOnly) && m.Name != "ours Angle (default)" &&
          m.Name != "vtkPolyDataTangents")
      {
        continue;
      }
      for (int threads : { 1, 2 })
      {
        const bool serialOnly = m.Name.rfind("reference", 0) == 0;
        // The bare loop takes only float arrays: not the double-point cases.
        if (m.Name.rfind("reference: bare", 0) == 0 && c.Name.rfind("sphere", 0) != 0)
        {
          continue;
        }
        if ((c.Large && threads == 1) || (serialOnly && threads == 2))
        {
          continue;
        }
        vtkSMPTools::Initialize(threads);
        Stats s;
        std::vector<double> ms;
        vtkSmartPointer<vtkPolyData> out;
        s.PeakMiB = PeakMiB([&] { out = m.Run(c.Mesh); });
        for (int r = 0; r < c.Repeats; ++r)
        {
          const auto t0 = std::chrono::steady_clock::now();
          out = m.Run(c.Mesh);
          ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
              .count());
        }
        std::sort(ms.begin(), ms.end());
        s.MedianMs = ms[ms.size() / 2];
        s.Mtris = ntri / (s.MedianMs * 1e3);
        Measure(out, c.Analytic, s);
        std::printf("| %s | %s | %d | %.1f | %.1f | %s | %s | %lld | %lld | %.0f | %.0f |\n",
                    c.Name.c_str(), m.Name.c_str(), threads, s.MedianMs, s.Mtris,
                    c.Analytic ? std::to_string(s.MeanErr).c_str() : "-",
                    c.Analytic ? std::to_string(s.MaxErr).c_str() : "-",
                    static_cast<long long>(s.NaNs), static_cast<long long>(s.Zeros), s.PeakMiB,
                    s.PeakMiB * 1048576.0 / ntri);
        std::fflush(stdout);
      }
    }
  }
  std::printf("\n%s triangles: sphere 2048x1024 = %.0f\n", "number of",
              quick ? 0.0 : static_cast<double>(cases[2].Mesh->GetNumberOfPolys()));
  return 0;
}

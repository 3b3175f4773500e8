// vtkTangentSpaceFilter has no shared mutable state: two filters executing at
// the same time in two std::threads, on different meshes, give bit-identical
// results to running them one after the other; and every SMP backend VTK was
// built with gives the same bits at 1, 2 and 4 threads.
#include "TangentTestUtilities.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkSMPTools.h"

#include <cstring>
#include <thread>

using namespace tangent_test;

namespace
{
/// The frame arrays of one execution, as bits.
struct Result
{
  std::vector<float> Tangents, Binormals, Normals;
  vtkIdType Points = 0;
  bool operator==(const Result& o) const
  {
    return Points == o.Points && Tangents == o.Tangents && Binormals == o.Binormals &&
      Normals == o.Normals;
  }
};

std::vector<float> Values(vtkDataArray* a)
{
  std::vector<float> v;
  if (a)
  {
    v.resize(a->GetNumberOfValues());
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      v[i] = static_cast<float>(a->GetVariantValue(i).ToDouble());
    }
  }
  return v;
}

Result Run(vtkPolyData* mesh)
{
  vtkNew<vtkTangentSpaceFilter> filter;
  filter->SetInputData(mesh);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkPointData* pd = out->GetPointData();
  return Result{ Values(pd->GetArray("Tangents")), Values(pd->GetArray("Binormals")),
                 Values(pd->GetNormals()), out->GetNumberOfPoints() };
}

/// A uv sphere (welded seam, repaired poles) and a grid with mirrored halves
/// (split points): between them every stage of the filter runs.
vtkSmartPointer<vtkPolyData> Sphere()
{
  return TexturedSphere(256, 128);
}

vtkSmartPointer<vtkPolyData> MirroredGrid()
{
  auto grid = MakeGrid(301, 201);
  vtkDataArray* tc = grid->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < tc->GetNumberOfTuples(); ++i)
  {
    const double u = tc->GetComponent(i, 0);
    tc->SetComponent(i, 0, u < 0.5 ? u : 1.0 - u); // mirrored about u = 0.5
  }
  return grid;
}
} // namespace

int TestTangentSpaceThreads(int, char*[])
{
  auto sphere = Sphere();
  auto grid = MirroredGrid();
  const Result sphereAlone = Run(sphere);
  const Result gridAlone = Run(grid);
  Check(!sphereAlone.Tangents.empty() && gridAlone.Points > grid->GetNumberOfPoints(),
        "references: frames on the sphere, split points on the mirrored grid");

  bool identical = true;
  for (int round = 0; round < 4; ++round)
  {
    Result sphereConcurrent, gridConcurrent;
    std::thread a([&] { sphereConcurrent = Run(sphere); });
    std::thread b([&] { gridConcurrent = Run(grid); });
    a.join();
    b.join();
    identical = identical && sphereConcurrent == sphereAlone && gridConcurrent == gridAlone;
  }
  Check(identical, "two filters at once in two std::threads: bit-identical, 4 rounds");

  std::cout << "  SMP backend " << vtkSMPTools::GetBackend() << "\n";
  for (const char* backend : { "Sequential", "STDThread", "TBB" })
  {
    for (int threads : { 1, 2, 4 })
    {
      vtkSMPTools::Config config;
      config.MaxNumberOfThreads = threads;
      config.Backend = backend;
      Result s, g;
      bool used = false;
      vtkSMPTools::LocalScope(config,
                              [&]
                              {
                                used = std::strcmp(vtkSMPTools::GetBackend(), backend) == 0;
                                s = Run(sphere);
                                g = Run(grid);
                              });
      if (!used)
      {
        break; // VTK was built without this backend
      }
      Check(s == sphereAlone && g == gridAlone,
            std::string(backend) + " at " + std::to_string(threads) +
              " threads: bit-identical to the reference");
    }
  }
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

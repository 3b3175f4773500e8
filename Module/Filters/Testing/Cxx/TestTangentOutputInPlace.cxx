// vtkTangentSpaceFilter's output written over its own work buffer
// (PlanetFrameOutput.cxx) must be the output written into arrays of its own,
// to the bit: every mesh and option here is run with every block from malloc
// (the output in arrays of its own), then with every block mapped in small
// pages and in huge pages (the tangents over the buffer, the binormals cut from
// its end), then with the buffer mapped and the binormals' block from malloc
// (the tangents over the buffer, the binormals apart), on 1, 2 and 4 threads,
// and every output array and point is compared byte for byte. The meshes
// are large enough for the parallel rounds of RewriteInPlace (over 65536
// points) and small enough for a block with no room for the binormals (a
// dozen points); the rounds themselves are checked
// against their bound, and so is that a large block from malloc comes with
// its pages (populated: malloc may have mapped it afresh). Under
// AddressSanitizer no block is mapped, every run would take the first path:
// the test runs only that one there.
#include "PlanetFrameBuilder.h"
#include "PlanetZeroedMemory.h"
#include "TangentTestUtilities.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

using namespace tangent_test;

namespace
{
/// The bytes of every array a filter run gives, and the points.
struct Result
{
  vtkIdType Points = 0;
  std::vector<std::string> Names;
  std::vector<std::vector<char>> Bytes;
};

void Append(Result& r, const std::string& name, vtkDataArray* a)
{
  r.Names.push_back(name);
  if (!a)
  {
    r.Bytes.emplace_back();
    return;
  }
  const auto* p = static_cast<const char*>(a->GetVoidPointer(0));
  r.Bytes.emplace_back(p, p + a->GetNumberOfValues() * a->GetDataTypeSize());
}

Result Run(vtkPolyData* mesh, bool binormals, bool handedness, int mappedBlocks, int threads)
{
  // Mode 3: the frames' block (40 bytes a point) mapped, the binormals' (12)
  // from malloc, as in a warm run of a large mesh.
  planetshading::SetMappedBlocks(mappedBlocks,
                                 static_cast<std::size_t>(24 * mesh->GetNumberOfPoints()));
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkTangentSpaceFilter> f;
  f->SetInputData(mesh);
  f->SetComputeBinormals(binormals);
  f->SetTangentsWithHandedness(handedness);
  f->GlobalWarningDisplayOff();
  f->Update();
  vtkPolyData* out = f->GetOutput();
  Result r;
  r.Points = out->GetNumberOfPoints();
  for (const char* name : { "Tangents", "Binormals", "Normals", "TCoords" })
  {
    Append(r, name, out->GetPointData()->GetArray(name));
  }
  Append(r, "points", out->GetPoints() ? out->GetPoints()->GetData() : nullptr);
  planetshading::SetMappedBlocks(-1);
  return r;
}

/// Which arrays differ between a and b (empty: none).
std::string Differences(const Result& a, const Result& b)
{
  std::string d = a.Points == b.Points ? "" : "the number of points ";
  for (std::size_t i = 0; i < a.Names.size(); ++i)
  {
    if (a.Bytes[i] != b.Bytes[i])
    {
      d += a.Names[i] + " ";
    }
  }
  return d;
}

/// A grid whose u mirrors at x = 1/2 (u = |2x - 1|): the points on that line
/// are split.
vtkSmartPointer<vtkPolyData> MirrorLineGrid(int nx, int ny)
{
  auto pd = MakeGrid(nx, ny);
  vtkDataArray* tc = pd->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    tc->SetComponent(i, 0, std::abs(2.0 * pd->GetPoint(i)[0] - 1.0));
  }
  return pd;
}

vtkSmartPointer<vtkPolyData> WithoutNormals(vtkPolyData* in)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(in);
  pd->GetPointData()->SetNormals(nullptr);
  return pd;
}

#if defined(__linux__) && !defined(PLANET_ASAN)
/// How many of the pages wholly inside [p, p + bytes) are resident, of how many.
std::pair<std::size_t, std::size_t> ResidentPages(const void* p, std::size_t bytes)
{
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t from = (at + page - 1) / page * page, to = (at + bytes) / page * page;
  std::vector<unsigned char> resident((to - from) / page);
  if (resident.empty() || mincore(reinterpret_cast<void*>(from), to - from, resident.data()) != 0)
  {
    return { 0, resident.size() };
  }
  std::size_t n = 0;
  for (unsigned char r : resident)
  {
    n += r & 1;
  }
  return { n, resident.size() };
}
#endif
} // namespace

int TestTangentOutputInPlace(int, char*[])
{
#if defined(__linux__) && !defined(PLANET_ASAN)
  // A block from malloc of 4 MiB or more comes populated, written or not:
  // malloc may have mapped it afresh (PlanetZeroedMemory.h).
  planetshading::SetMappedBlocks(0); // every block from malloc
  for (const bool written : { true, false })
  {
    const std::size_t bytes = std::size_t(9) << 20;
    void* block = planetshading::AllocateZeroed(bytes, written);
    const auto resident = ResidentPages(block, bytes);
    Check(resident.second > 0 && resident.first == resident.second,
          std::string("a 9 MiB block from malloc") + (written ? ", to be written," : "") + " has " +
            std::to_string(resident.first) + " of its " + std::to_string(resident.second) +
            " pages resident");
    planetshading::FreeZeroed(block);
  }
  planetshading::SetMappedBlocks(-1);
#endif

  // The rounds: contiguous from 0 to n, and each after the first writes only
  // over records that earlier rounds have read (to * hi <= from * lo).
  for (const vtkIdType n : { vtkIdType(0), vtkIdType(12), vtkIdType(65536), vtkIdType(65537),
                             vtkIdType(131841), vtkIdType(2100225), vtkIdType(1) << 31 })
  {
    for (const auto& bytes : { std::make_pair(40, 24), std::make_pair(24, 12),
                               std::make_pair(24, 16), std::make_pair(40, 39) })
    {
      const auto rounds = planetshading::InPlaceRounds(n, bytes.first, bytes.second);
      bool ok = !rounds.empty() && rounds.front().first == 0 && rounds.back().second == n &&
        rounds.size() < 2000;
      for (std::size_t r = 0; ok && r < rounds.size(); ++r)
      {
        const vtkIdType lo = rounds[r].first, hi = rounds[r].second;
        ok = (r == 0 ||
              (lo == rounds[r - 1].second && hi > lo && bytes.second * hi <= bytes.first * lo));
      }
      Check(ok,
            "the in-place rounds of " + std::to_string(n) + " records of " +
              std::to_string(bytes.first) + " -> " + std::to_string(bytes.second) + " bytes");
    }
  }

  struct Mesh
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Data;
    bool Splits = false; // the output has more points than the input
  };
  const auto sphere = TexturedSphere(512, 256); // 131,000 points: parallel rounds
  const Mesh meshes[] = {
    { "sphere 512x256", sphere },
    { "sphere 512x256 without normals (normals written too)", WithoutNormals(sphere) },
    { "grid 301x300 mirrored at x = 1/2 (split points)", MirrorLineGrid(301, 300), true },
    { "torus 400x200 (welded seams)", MakeTorus(400, 200) },
    { "grid 4x3 (no room for the binormals)", MakeGrid(4, 3) },
  };
  for (const Mesh& mesh : meshes)
  {
    for (int options = 0; options < 4; ++options)
    {
      const bool binormals = options & 1, handedness = options & 2;
      const std::string what = mesh.Name + (binormals ? ", binormals" : ", no binormals") +
        (handedness ? ", handedness" : ", no handedness");
      const Result own = Run(mesh.Data, binormals, handedness, 0, 2);
      Check((own.Points > mesh.Data->GetNumberOfPoints()) == mesh.Splits && !own.Bytes[0].empty() &&
              own.Bytes[1].empty() != binormals,
            what + ": the output has its arrays");
#if defined(PLANET_ASAN)
      continue; // no block is mapped: the same path again
#endif
      for (int mapped : { 1, 2, 3 })
      {
        for (int threads : { 1, 2, 4 })
        {
          const std::string d =
            Differences(own, Run(mesh.Data, binormals, handedness, mapped, threads));
          const char* how[] = { "", "every block mapped in small pages",
                                "every block mapped in huge pages",
                                "the frames' block mapped, the binormals' not" };
          Check(d.empty(),
                what + ", " + how[mapped] + ", " + std::to_string(threads) + " thread(s): " + d +
                  "differ from the output written into arrays of its own");
        }
      }
    }
  }
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

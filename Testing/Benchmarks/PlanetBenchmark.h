// What RenderBenchmark and AtmosphereBenchmark share: their command line
// (a texture folder and flags), the bundled textures, and the frame timing.
//
// Frame timing: every variant of a benchmark lives in one window, one visible
// at a time, and the frames are interleaved round-robin, so the machine's
// noise (a shared virtual machine's speed moves within a run) hits every
// variant alike, which the ratios between variants need. Each frame waits for
// the GPU (WaitForCompletion), and the shown variant turns a little so that
// every frame really draws.
#ifndef PlanetBenchmark_h
#define PlanetBenchmark_h

#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace planet_benchmark
{
using Clock = std::chrono::steady_clock;

inline double Ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// A benchmark's command line: PROGRAM TEXTURE_DIR [flags...].
struct Arguments
{
  std::string TextureDir;
  std::set<std::string> Flags;
  bool Has(const char* flag) const { return this->Flags.count(flag) > 0; }
};

/// Parses PROGRAM TEXTURE_DIR [flags]; exits with the usage (status 2) when
/// the folder is missing or a flag is not one of `known`.
inline Arguments ParseArguments(int argc, char* argv[], const std::vector<std::string>& known)
{
  std::string usage = std::string("Usage: ") + (argc > 0 ? argv[0] : "benchmark") + " TEXTURE_DIR";
  for (const std::string& flag : known)
  {
    usage += " [" + flag + "]";
  }
  Arguments a;
  if (argc < 2 || argv[1][0] == '-')
  {
    std::fprintf(stderr, "%s\n", usage.c_str());
    std::exit(2);
  }
  a.TextureDir = argv[1];
  for (int i = 2; i < argc; ++i)
  {
    if (std::find(known.begin(), known.end(), argv[i]) == known.end())
    {
      std::fprintf(stderr, "unknown argument '%s'\n%s\n", argv[i], usage.c_str());
      std::exit(2);
    }
    a.Flags.insert(argv[i]);
  }
  return a;
}

/// A bundled texture, mipmapped and linearly filtered, in the given colour
/// space; exits naming the file when it cannot be read.
inline vtkSmartPointer<vtkTexture> ReadTexture(const std::string& dir, const char* name, bool srgb)
{
  const std::string file = dir + "/" + name;
  vtkSmartPointer<vtkImageReader2> reader = vtkSmartPointer<vtkImageReader2>::Take(
    vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    std::exit(1);
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  auto t = vtkSmartPointer<vtkTexture>::New();
  t->SetInputData(reader->GetOutput());
  t->InterpolateOn();
  t->MipmapOn();
  t->SetUseSRGBColorSpace(srgb);
  return t;
}

/// Renders one frame and waits until the GPU has drawn it.
inline void Frame(vtkRenderWindow* window)
{
  window->Render();
  vtkOpenGLRenderWindow::SafeDownCast(window)->WaitForCompletion();
}

/// One window size's timings of every variant.
struct Timings
{
  std::vector<double> FirstMs;  ///< each variant's first frame (compile and upload)
  std::vector<double> MedianMs; ///< each variant's median frame
};

/**
 * Times `variants` variants in `window`, round-robin: `show(k)` makes variant
 * k the visible one (and turns it a little). Each variant's first frame is
 * timed apart (shader compile and uploads), a second is drawn untimed, then
 * `frames` timed frames of each, interleaved.
 */
inline Timings TimeInterleaved(vtkRenderWindow* window, std::size_t variants,
                               const std::function<void(std::size_t)>& show, int frames)
{
  Timings t;
  t.FirstMs.resize(variants);
  t.MedianMs.resize(variants);
  std::vector<std::vector<double>> ms(variants);
  for (std::size_t v = 0; v < variants; ++v)
  {
    show(v);
    const auto t0 = Clock::now();
    Frame(window);
    t.FirstMs[v] = Ms(t0, Clock::now());
    Frame(window);
  }
  for (int f = 0; f < frames; ++f)
  {
    for (std::size_t v = 0; v < variants; ++v)
    {
      show(v);
      const auto a = Clock::now();
      Frame(window);
      ms[v].push_back(Ms(a, Clock::now()));
    }
  }
  for (std::size_t v = 0; v < variants; ++v)
  {
    std::sort(ms[v].begin(), ms[v].end());
    t.MedianMs[v] = ms[v].empty() ? 0.0 : ms[v][ms[v].size() / 2];
  }
  return t;
}
} // namespace planet_benchmark

#endif

// The atmosphere's pixels against the reference integrator: the GPU's
// radiance at day-side pixels of three views (the disc at phase 60 degrees,
// the day-side limb, the limb near the terminator) compared with the model
// integrated on the CPU in double precision with many steps along the same
// rays, at the default number of view segments. Printed with the error of the
// shaders' algorithm on the CPU and of the reference rounded to 8 bits.
#include "PlanetAtmosphereScene.h"

#include <chrono>
#include <cstdio>

int TestPlanetAtmosphereReference(int, char*[])
{
  planet_test::AtmosphereScene scene(400, 400, 256);
  scene.Actor->GetProperty()->SetColor(0.3, 0.3, 0.3);
  scene.Atmosphere->SetExposure(2.0); // bright pixels: a small 8-bit floor
  const auto start = std::chrono::steady_clock::now();
  planet_test::AtmosphereComparison comparison(scene, planet_test::ReferenceViews(), 16);
  std::printf("%zu day-side samples, reference in %.1f s\n", comparison.Samples.size(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  planet_test::Expect(comparison.Samples.size() > 300, "enough day-side samples");

  const int segments = scene.Atmosphere->GetViewSamples();
  planet_test::RelativeError gpu, cpu, floor;
  comparison.Measure(segments, gpu, cpu, floor);
  std::printf("%d segments: GPU relative RMS %.4f max %.4f; algorithm on the CPU %.4f / %.4f; "
              "8-bit floor %.4f / %.4f\n",
              segments, gpu.Rms(), gpu.Max, cpu.Rms(), cpu.Max, floor.Rms(), floor.Max);
  // The target is 3 % RMS; measured 1.0 % on llvmpipe (the algorithm 0.75 %).
  planet_test::Expect(gpu.Rms() <= 0.03, "GPU relative RMS error <= 3 % against the reference");
  planet_test::Expect(gpu.Max <= 0.10, "GPU max relative error <= 10 %");
  // The GPU follows the algorithm: it differs from it by float and 8 bits only.
  planet_test::Expect(std::abs(gpu.Rms() - cpu.Rms()) <= 2.0 * floor.Rms() + 0.005,
                      "GPU error = the algorithm's error within the 8-bit floor");
  return planet_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

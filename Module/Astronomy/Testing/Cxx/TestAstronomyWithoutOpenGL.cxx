// The astronomy module is usable where there is no OpenGL (a script that
// wants the sun's position, pvbatch): the sun is placed and the atmosphere's
// presets set, and no OpenGL library nor rendering module is mapped into the
// process.
#include "PlanetLoadedLibraries.h"

#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkSunEphemeris.h"

#include <cmath>
#include <iostream>

int TestAstronomyWithoutOpenGL(int, char*[])
{
  vtkNew<vtkSunEphemeris> sun;
  const bool parsed = sun->SetUTC("2024-06-20T20:51:00Z");
  vtkNew<vtkLight> light;
  sun->ApplyToLight(light);
  vtkNew<vtkPlanetAtmosphere> air;
  air->SetMarsPreset();

  int failures = 0;
  // Near the June solstice the sun stands over the tropic of Cancer.
  if (!parsed || std::abs(sun->GetSubsolarLatitude() - 23.44) > 0.1)
  {
    std::cerr << "FAILED: subsolar latitude " << sun->GetSubsolarLatitude() << "\n";
    ++failures;
  }
  failures += planettest::CountOpenGLLoaded("the astronomy module", "PlanetShadingAstronomy");
  return failures == 0 ? 0 : 1;
}

// The PRECOMPUTED atmosphere's tables on the GPU (a private unit of the
// module): float textures made from PlanetScatteringTables (the
// transmittance and the sky's irradiance in 2D, the in-scattering volume's
// two parts in 3D), shared on the CPU
// by all mappers of the same parameters and uploaded again only when they
// change. A SINGLE_SCATTERING atmosphere, or none, uploads and binds nothing.
#ifndef PlanetAtmosphereTextures_h
#define PlanetAtmosphereTextures_h

#include "vtkSmartPointer.h"

#include <memory>

class vtkOpenGLRenderWindow;
class vtkPlanetAtmosphere;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace planetshading
{
struct ScatteringTables;

class AtmosphereTextures
{
public:
  AtmosphereTextures();
  ~AtmosphereTextures();

  /// Whether `atmosphere` draws with the tables (PRECOMPUTED).
  static bool UsesTables(vtkPlanetAtmosphere* atmosphere);

  /// Before drawing: uploads the tables if they changed, and binds them.
  void Activate(vtkPlanetAtmosphere* atmosphere, vtkOpenGLRenderWindow* window);
  /// The samplers' texture units, if the program reads the tables.
  void SetUniforms(vtkShaderProgram* program) const;
  /// After drawing.
  void Deactivate();
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  std::shared_ptr<const ScatteringTables> Uploaded;
  vtkSmartPointer<vtkTextureObject> Textures[4];
  bool Active = false;
};
} // namespace planetshading

#endif

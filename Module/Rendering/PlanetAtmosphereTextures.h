// The PRECOMPUTED atmosphere's tables on the GPU (a private unit of the
// module): float textures made from PlanetScatteringTables (the
// transmittance and the sky's irradiance in 2D, the in-scattering volume's
// two parts in 3D), shared on the CPU
// by all mappers of the same parameters and uploaded again only when they
// change. A SINGLE_SCATTERING atmosphere, or none, uploads and binds nothing.
#ifndef PlanetAtmosphereTextures_h
#define PlanetAtmosphereTextures_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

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

  /// For a mapper's shaders: records the model they are made for (true: the tables).
  bool BuildFor(vtkPlanetAtmosphere* atmosphere);
  /// Whether the atmosphere's model has changed since BuildFor.
  bool ModelChanged(vtkPlanetAtmosphere* atmosphere) const;

  /// Before drawing: uploads the tables if they changed, and binds them.
  void Activate(vtkPlanetAtmosphere* atmosphere, vtkOpenGLRenderWindow* window);
  /// The samplers' texture units, if the program reads the tables.
  void SetUniforms(vtkShaderProgram* program) const;
  /// After drawing.
  void Deactivate();
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  std::shared_ptr<const ScatteringTables> Uploaded;
  vtkMTimeType UploadedFor = 0; // the atmosphere's MTime when Uploaded was looked up
  bool BuiltWithTables = false;
  vtkSmartPointer<vtkTextureObject> Textures[4];
  bool Active = false;
};
} // namespace planetshading

#endif

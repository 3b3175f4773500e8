/**
 * @class   vtkIcosphereSource
 * @brief   a sphere of nearly equal triangles, without texture coordinates
 *
 * vtkIcosphereSource makes the icosahedron with each triangle cut into four
 * `Subdivisions` times, its points pushed out onto the sphere of `Radius`
 * around the origin, with exact point normals (the points' directions) and
 * the triangles wound outwards. It has no seam, no poles and no texture
 * coordinates: draw it with vtkPlanetMapper's SphericalTextureCoordinates,
 * which computes them per fragment. 20 * 4^Subdivisions triangles.
 *
 * @sa vtkPlanetMapper vtkTexturedSphereSource
 */

#ifndef vtkIcosphereSource_h
#define vtkIcosphereSource_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkIcosphereSource : public vtkPolyDataAlgorithm
{
public:
  static vtkIcosphereSource* New();
  vtkTypeMacro(vtkIcosphereSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Radius of the sphere (default 1).
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// How many times each triangle is cut into four (default 4: 5,120 triangles).
  vtkSetClampMacro(Subdivisions, int, 0, 10);
  vtkGetMacro(Subdivisions, int);
  ///@}

protected:
  vtkIcosphereSource();
  ~vtkIcosphereSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Radius = 1.0;
  int Subdivisions = 4;

private:
  vtkIcosphereSource(const vtkIcosphereSource&) = delete;
  void operator=(const vtkIcosphereSource&) = delete;
};

#endif

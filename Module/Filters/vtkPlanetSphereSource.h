/**
 * @class   vtkPlanetSphereSource
 * @brief   a uv sphere with the planet layers' texture coordinates, in pieces
 *
 * vtkPlanetSphereSource makes the sphere the planet layers expect: 2N x N
 * quads (Resolution N) as triangles (one per quad at the poles), point
 * normals, and texture coordinates "TextureCoordinates" with u from 0 at +x
 * towards +y to 1 and v = 0.5 + latitude / 180, about Center with Radius: a
 * map's left edge (180 W for the bundled ones) along +x, as on
 * vtkTexturedSphereSource. Like vtkTexturedSphereSource, the u = 0 and
 * u = 1 columns and each pole's points are duplicated per column, so the
 * texture has no seam; vtkTangentSpaceFilter welds them back for its frames.
 *
 * Distributed-safe, unlike a sphere mapped afterwards with Texture Map to
 * Sphere (which centres each piece on its own bounds): piece p of P is the
 * latitude bands p/P to (p+1)/P, and each ghost level asked for adds a band
 * on each side, marked in vtkGhostType (ghost cells, and points only ghost
 * cells use), so every process computes the same coordinates and, with the
 * tangent filter's ghost cells, the same frames as one process.
 *
 * @sa vtkTexturedSphereSource vtkTangentSpaceFilter
 */
#ifndef vtkPlanetSphereSource_h
#define vtkPlanetSphereSource_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkPlanetSphereSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPlanetSphereSource* New();
  vtkTypeMacro(vtkPlanetSphereSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Latitude bands N (default 128): 2N x N quads.
  vtkSetClampMacro(Resolution, int, 2, 16384);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// The sphere's radius (default 1) and centre (default the origin).
  vtkSetClampMacro(Radius, double, 1e-30, 1e30);
  vtkGetMacro(Radius, double);
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

protected:
  vtkPlanetSphereSource();
  ~vtkPlanetSphereSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int Resolution = 128;
  double Radius = 1.0;
  double Center[3] = { 0.0, 0.0, 0.0 };

private:
  vtkPlanetSphereSource(const vtkPlanetSphereSource&) = delete;
  void operator=(const vtkPlanetSphereSource&) = delete;
};

#endif

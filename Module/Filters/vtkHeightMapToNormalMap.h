/**
 * @class   vtkHeightMapToNormalMap
 * @brief   tangent-space normal map of an equirectangular planet height map
 *
 * The input is a 2D image covering the whole planet in longitude (x, u = 0..1
 * east, periodic) and latitude (y, v = 0 south .. 1 north), with the height in
 * its first component (or the luminance of RGB). The output is the
 * tangent-space normal map for the frame vtkTangentSpaceFilter computes on a
 * uv sphere: T east (+u), B north (+v), N up. Heights are
 * value / (maximum of the scalar type) * HeightScale, in units of the planet's
 * radius.
 *
 * The gradient uses the spherical metric: a texel spans 2 pi cos(latitude) / W
 * radii east-west and pi / H radii north-south, so the east-west slope grows
 * towards the poles as the texels shrink (cos(latitude) is clamped at
 * MinimumCosLatitude to keep the poles finite). Central differences, wrapping
 * in longitude, one-sided at the poles.
 *
 * Output: 3-component unsigned char 128 + 127 n (flat = (128, 128, 255), as
 * vtkPlanetMapper decodes it) with green = +v (the
 * OpenGL convention vtkPlanetMapper expects by default), or float components in
 * [-1, 1] with OutputFloatOn().
 *
 * @sa vtkPlanetMapper
 */

#ifndef vtkHeightMapToNormalMap_h
#define vtkHeightMapToNormalMap_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkHeightMapToNormalMap : public vtkImageAlgorithm
{
public:
  static vtkHeightMapToNormalMap* New();
  vtkTypeMacro(vtkHeightMapToNormalMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Height of the largest input value, in planet radii (default 0.01).
  vtkSetMacro(HeightScale, double);
  vtkGetMacro(HeightScale, double);
  ///@}

  ///@{
  /// Lower bound of cos(latitude) in the metric (default 0.01).
  vtkSetClampMacro(MinimumCosLatitude, double, 1e-6, 1.0);
  vtkGetMacro(MinimumCosLatitude, double);
  ///@}

  ///@{
  /// Float output in [-1, 1] instead of unsigned char (default off).
  vtkSetMacro(OutputFloat, bool);
  vtkGetMacro(OutputFloat, bool);
  vtkBooleanMacro(OutputFloat, bool);
  ///@}

protected:
  vtkHeightMapToNormalMap() = default;
  ~vtkHeightMapToNormalMap() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HeightScale = 0.01;
  double MinimumCosLatitude = 0.01;
  bool OutputFloat = false;

private:
  vtkHeightMapToNormalMap(const vtkHeightMapToNormalMap&) = delete;
  void operator=(const vtkHeightMapToNormalMap&) = delete;
};

#endif

/**
 * @class   vtkPlanetFieldToImage
 * @brief   resamples a field on a planet's mesh into an equirectangular image
 *
 * vtkPlanetFieldToImage lets an array stand in for one of vtkPlanetMapper's
 * texture layers: a model's cloud fraction as the cloud density (with its
 * shadows), an emission array as the city lights, a land/sea array as the
 * water mask. Its input is any dataset around the origin (a model grid from
 * vtkNetCDFCFReader or vtkMPASReader, a vtkPolyData sphere) with the array
 * chosen by SetInputArrayToProcess (point or cell data, first component);
 * its output is an equirectangular image of Width x Height pixels, longitude
 * from left to right starting at LongitudeAtLeft (default -180, as the
 * bundled maps), latitude from the bottom (south) row up, each pixel the
 * field at the point of the mesh closest to the pixel's centre direction:
 * a cell's value for cell data, the cell's interpolation of its points' values
 * for point data. The model's frame has longitude 0 along +x and 90 E along +y
 * (as VTK's NetCDF readers make it); SetLongitudeAtX(-180) reads a mesh in
 * vtkTexturedSphereSource's frame.
 *
 * Values map linearly from ValueRange (default 0 to 1) to 0..255 (clamped), in
 * one 8-bit channel, as the layers' masks want them; NaN becomes NanValue
 * (default 0: no cloud, no light, land). A cell-less input, or an array that
 * is missing, gives an empty image and an error naming the array.
 *
 * @sa vtkPlanetMapper vtkHeightMapToNormalMap
 */

#ifndef vtkPlanetFieldToImage_h
#define vtkPlanetFieldToImage_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkPlanetFieldToImage : public vtkImageAlgorithm
{
public:
  static vtkPlanetFieldToImage* New();
  vtkTypeMacro(vtkPlanetFieldToImage, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The image's size in pixels (defaults 1024 x 512).
  vtkSetClampMacro(Width, int, 2, 65536);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 1, 32768);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /// The field values that map to 0 and 255 (default 0 and 1).
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

  ///@{
  /// The pixel value of NaN (default 0).
  vtkSetClampMacro(NanValue, int, 0, 255);
  vtkGetMacro(NanValue, int);
  ///@}

  ///@{
  /**
   * The longitude of the image's left edge (default -180) and the longitude
   * along the mesh's +x (default 0, a geographic frame), in degrees.
   */
  vtkSetMacro(LongitudeAtLeft, double);
  vtkGetMacro(LongitudeAtLeft, double);
  vtkSetMacro(LongitudeAtX, double);
  vtkGetMacro(LongitudeAtX, double);
  ///@}

protected:
  vtkPlanetFieldToImage();
  ~vtkPlanetFieldToImage() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  /// The whole input, whatever the image's extent (the input is a mesh, not an image).
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
                          vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int Width = 1024;
  int Height = 512;
  double ValueRange[2] = { 0.0, 1.0 };
  int NanValue = 0;
  double LongitudeAtLeft = -180.0;
  double LongitudeAtX = 0.0;

private:
  vtkPlanetFieldToImage(const vtkPlanetFieldToImage&) = delete;
  void operator=(const vtkPlanetFieldToImage&) = delete;
};

#endif

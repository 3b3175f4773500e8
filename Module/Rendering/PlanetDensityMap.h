// The cloud density as a one-channel 8-bit texture of its own, for the cloud
// shadows' read (a private unit of the module).
//
// The shadow reads the density a second time, at the place the sun's ray
// meets the cloud shell. Read from the packed cloud texture that is a 4-byte
// texel for one value; on a software rasteriser the read's cost follows the
// bytes it touches, and a 1-byte texel costs about what any extra read of a
// one-channel mask costs. The map is made from the density's source at upload
// (the mask's first channel, the cloud image's alpha, or the luminance of its
// stored values, as the shader would compute them) and remade when the source
// changes; it is not made for images that are not 8-bit (the shader then reads
// the density itself, as before).
#ifndef PlanetDensityMap_h
#define PlanetDensityMap_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkWeakPointer.h"

class vtkWindow;

namespace planetshading
{
class DensityMap
{
public:
  /// Where the density is in the source image.
  enum Source
  {
    FIRST_CHANNEL = 0, // a density mask
    ALPHA = 1,         // a 4-component cloud image
    LUMINANCE = 2      // a grey or RGB cloud image: the luminance of its stored values
  };

  /// The one-channel density of `texture`'s image, sampled as it is; null when not 8-bit.
  vtkTexture* Update(vtkTexture* texture, Source source);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  void Build(vtkImageData* image, Source source);

  vtkSmartPointer<vtkTexture> Map;
  vtkNew<vtkImageData> Image;
  vtkWeakPointer<vtkTexture> From;
  Source BuiltFrom = FIRST_CHANNEL;
  vtkMTimeType BuiltAt = 0;
};
} // namespace planetshading

#endif

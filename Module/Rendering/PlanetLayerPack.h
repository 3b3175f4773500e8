// A mask layer packed into the alpha of a colour layer's texture, so that the
// shader reads one texture instead of two (a private unit of the module).
//
// On a software rasteriser every mipmapped texture read costs about a third
// of a plain textured frame, and a mask needs only one channel: an sRGB
// texture keeps its alpha linear, so an 8-bit mask fits there exactly. The
// pack is made at upload from the two source images and remade when either
// changes (their MTime or the textures'); it is not made when packing would
// lose or change anything (images that are not 8-bit, sizes that differ, a
// colour image that has its own alpha).
#ifndef PlanetLayerPack_h
#define PlanetLayerPack_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkWeakPointer.h"

#include <string>

class vtkUnsignedCharArray;
class vtkWindow;

namespace planetshading
{
/// Gives `to` the sampling of `from` (interpolation, mipmaps, wrapping,
/// anisotropy), for a texture made from another's image.
void CopySampling(vtkTexture* from, vtkTexture* to);
/// Whether `a` and `b` are sampled alike (what CopySampling copies; their
/// border colours only where the wrap mode samples them, ClampToBorder).
bool SameSampling(vtkTexture* a, vtkTexture* b);
/// The image's scalars when they are 8-bit, else null (also for no image).
vtkUnsignedCharArray* EightBitScalars(vtkImageData* image);
/// The newest change to a texture or to its image.
vtkMTimeType ChangedAt(vtkTexture* texture);

class LayerPack
{
public:
  /**
   * The texture holding `colour`'s image in RGB and the first channel of
   * `mask`'s in alpha, sampled as `colour` is; null, with the reason in
   * `why`, when the two cannot be packed without loss.
   */
  vtkTexture* Update(vtkTexture* colour, vtkTexture* mask, std::string& why);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  /// Whether the pack is older than either source.
  bool IsStale(vtkTexture* colour, vtkTexture* mask) const;
  void Build(vtkImageData* colour, vtkImageData* mask);

  vtkSmartPointer<vtkTexture> Packed;
  vtkNew<vtkImageData> Image;
  vtkWeakPointer<vtkTexture> ColourSource, MaskSource;
  vtkMTimeType BuiltAt = 0;
};
} // namespace planetshading

#endif

// Two colour layers of one size in one 2D array texture, so that the shader
// reads one texture where each fragment shows only one of them: the day
// colour on the lit side, the city lights on the other
// (vtkPlanetShaderComposer::SetDayNightInOneRead). A private unit of the
// module.
//
// On a software rasteriser the frame follows the number of texture reads,
// whatever the textures' sizes (RenderBenchmark, docs/benchmarks.md), so a
// read saved is a large part of a frame. The array holds the two images'
// pixels as they are, sampled as the first layer's texture is (VTK 9.1's
// vtkTexture makes only 2D and cube textures, so the array is made here with
// the filters, mipmaps and wrapping vtkOpenGLTexture gives a 2D texture); it
// is remade when either image changes (its MTime or its texture's).
#ifndef PlanetLayerArray_h
#define PlanetLayerArray_h

#include "vtkNew.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

class vtkOpenGLRenderWindow;
class vtkTexture;
class vtkWindow;

namespace planetshading
{
class LayerArray
{
public:
  LayerArray() = default;
  ~LayerArray();

  /**
   * Takes `first` and `second` (textures with their images) as the array's
   * layers 0 and 1; false when they cannot share one without loss: images
   * that are not 8-bit RGB or RGBA, sizes that differ or exceed
   * GL_MAX_TEXTURE_SIZE (VTK resamples those), or textures sampled
   * differently. Called in a render (the context's limit is asked once).
   */
  bool Update(vtkTexture* first, vtkTexture* second);

  /// Uploads the layers where they changed, and binds the array to a free
  /// texture unit of `window`: the unit for the sampler, -1 on failure.
  int Render(vtkOpenGLRenderWindow* window);
  void PostRender();

  void ReleaseGraphicsResources(vtkWindow* window);
  /// Frees the array and forgets its layers (when a render does not use it).
  void Release();

private:
  bool CanShare(vtkTexture* first, vtkTexture* second);
  bool IsStale() const;
  void Upload(vtkOpenGLRenderWindow* window);
  void SetSampling(int levels);

  vtkWeakPointer<vtkTexture> First, Second;
  vtkMTimeType UploadedAt = 0; // the sources' newest change at the upload
  vtkTimeStamp UploadTime;     // against the context's creation
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  vtkNew<vtkTextureObject> Object; // binds the array to a unit as VTK binds its textures
  unsigned int Handle = 0;
  int LargestSize = 0; // GL_MAX_TEXTURE_SIZE, once asked
};
} // namespace planetshading

#endif

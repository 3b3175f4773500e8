#include "PlanetLayerArray.h"

#include "PlanetLayerPack.h" // EightBitScalars, SameSampling, ChangedAt

#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace planetshading
{
namespace
{
/// The image's 8-bit RGB or RGBA scalars, else null.
vtkUnsignedCharArray* ColourScalars(vtkTexture* texture)
{
  vtkUnsignedCharArray* s = EightBitScalars(texture ? texture->GetInput() : nullptr);
  const int n = s ? s->GetNumberOfComponents() : 0;
  return n == 3 || n == 4 ? s : nullptr;
}

int Components(vtkTexture* texture)
{
  return ColourScalars(texture)->GetNumberOfComponents();
}
} // namespace

LayerArray::~LayerArray()
{
  this->ReleaseGraphicsResources(this->Window); // while its window lives
}

//------------------------------------------------------------------------------
bool LayerArray::CanShare(vtkTexture* first, vtkTexture* second)
{
  if (!ColourScalars(first) || !ColourScalars(second))
  {
    return false;
  }
  int d0[3], d1[3];
  first->GetInput()->GetDimensions(d0);
  second->GetInput()->GetDimensions(d1);
  if (!this->LargestSize)
  {
    // Asked once: Update runs in a render, its context current.
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &this->LargestSize);
  }
  // VTK resamples a 2D texture beyond the largest size; the array would fail.
  return std::equal(d0, d0 + 3, d1) && d0[2] == 1 && std::max(d0[0], d0[1]) <= this->LargestSize &&
    SameSampling(first, second) && first->GetUseSRGBColorSpace() == second->GetUseSRGBColorSpace();
}

//------------------------------------------------------------------------------
bool LayerArray::Update(vtkTexture* first, vtkTexture* second)
{
  if (!this->CanShare(first, second))
  {
    this->First = this->Second = nullptr;
    return false;
  }
  if (first != this->First || second != this->Second)
  {
    this->First = first;
    this->Second = second;
    this->UploadedAt = 0;
  }
  return true;
}

//------------------------------------------------------------------------------
bool LayerArray::IsStale() const
{
  return this->UploadedAt == 0 || ChangedAt(this->First) > this->UploadedAt ||
    ChangedAt(this->Second) > this->UploadedAt;
}

//------------------------------------------------------------------------------
int LayerArray::Render(vtkOpenGLRenderWindow* window)
{
  if (!this->First || !this->Second)
  {
    return -1;
  }
  if (window != this->Window)
  {
    this->ReleaseGraphicsResources(this->Window);
    this->Handle = 0; // (the old window gone: its context took the texture)
    this->UploadedAt = 0;
    this->Window = window;
  }
  if (this->Handle && window->GetContextCreationTime() > this->UploadTime)
  {
    this->Handle = 0; // a new context: the old one took the texture with it
    this->UploadedAt = 0;
  }
  if (!this->Handle || this->IsStale())
  {
    this->Upload(window);
  }
  this->Object->Activate();
  return this->Object->GetTextureUnit();
}

void LayerArray::PostRender()
{
  if (this->Handle)
  {
    this->Object->Deactivate();
  }
}

//------------------------------------------------------------------------------
void LayerArray::Upload(vtkOpenGLRenderWindow* window)
{
  if (!this->Handle)
  {
    window->MakeCurrent();
    glGenTextures(1, &this->Handle);
    this->Object->SetContext(window);
    this->Object->AssignToExistingTexture(this->Handle, GL_TEXTURE_2D_ARRAY);
    this->Object->AutoParametersOff(); // SetSampling sends them
  }
  this->Object->Activate(); // a unit of VTK's, the array bound to it (no checks of VTK's)
  // Both layers in the wider format: an RGB layer next to an RGBA one gets
  // an opaque alpha (the shader reads no alpha from it).
  const int components = std::max(Components(this->First), Components(this->Second));
  const GLenum format = components == 4 ? GL_RGBA : GL_RGB;
  const bool srgb = this->First->GetUseSRGBColorSpace();
  const GLint internal =
    components == 4 ? (srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8) : (srgb ? GL_SRGB8 : GL_RGB8);
  int dims[3];
  this->First->GetInput()->GetDimensions(dims);
  vtkOpenGLState* state = window->GetState();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, internal, dims[0], dims[1], 2, 0, format, GL_UNSIGNED_BYTE,
               nullptr);
  const std::size_t texels = static_cast<std::size_t>(dims[0]) * dims[1];
  vtkTexture* layers[2] = { this->First, this->Second };
  for (int layer = 0; layer < 2; ++layer)
  {
    // The image's own pixels where the formats agree; else a widened copy.
    vtkUnsignedCharArray* scalars = ColourScalars(layers[layer]);
    const int n = scalars->GetNumberOfComponents();
    const unsigned char* pixels = scalars->GetPointer(0);
    std::vector<unsigned char> widened;
    if (n != components)
    {
      widened.assign(texels * components, 255);
      for (std::size_t i = 0; i < texels; ++i)
      {
        std::memcpy(&widened[i * components], pixels + i * n, n);
      }
      pixels = widened.data();
    }
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, layer, dims[0], dims[1], 1, format,
                    GL_UNSIGNED_BYTE, pixels);
  }
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  this->SetSampling(static_cast<int>(std::floor(std::log2(std::max(dims[0], dims[1])))) + 1);
  this->Object->Deactivate();
  this->UploadedAt = std::max(ChangedAt(this->First), ChangedAt(this->Second));
  this->UploadTime.Modified();
}

//------------------------------------------------------------------------------
// The parameters vtkOpenGLTexture gives a 2D texture from its vtkTexture, as
// vtkTextureObject::SendParameters sends them, set here directly: VTK's
// texture object knows no array target (its checks abort on one in builds
// with assertions, such as ParaView's).
void LayerArray::SetSampling(int levels)
{
  vtkTexture* t = this->First;
  const bool mipmaps = t->GetInterpolate() && t->GetMipmap() && levels > 1;
  const GLint magnification = t->GetInterpolate() ? GL_LINEAR : GL_NEAREST;
  const GLint minification =
    mipmaps ? GL_LINEAR_MIPMAP_LINEAR : (t->GetInterpolate() ? GL_LINEAR : GL_NEAREST);
  // vtkTexture's wrap modes, in the order of its enumeration.
  const GLint wraps[] = { GL_CLAMP_TO_EDGE, GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER };
  const GLint wrap = wraps[std::min(std::max(t->GetWrap(), 0), 3)];
  const GLenum target = GL_TEXTURE_2D_ARRAY;
  glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
  glTexParameteri(target, GL_TEXTURE_WRAP_R, wrap);
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, minification);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, magnification);
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, t->GetBorderColor());
  glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  if (GLEW_EXT_texture_filter_anisotropic)
  {
    float most = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &most);
    const float asked = mipmaps ? t->GetMaximumAnisotropicFiltering() : 1.0f;
    glTexParameterf(target, GL_TEXTURE_MAX_ANISOTROPY_EXT, std::min(asked, most));
  }
  glTexParameterf(target, GL_TEXTURE_MIN_LOD, -1000.0f);
  glTexParameterf(target, GL_TEXTURE_MAX_LOD, 1000.0f);
  glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, mipmaps ? levels - 1 : 1000);
  if (mipmaps)
  {
    glGenerateMipmap(target);
  }
}

//------------------------------------------------------------------------------
void LayerArray::Release()
{
  this->ReleaseGraphicsResources(this->Window);
  this->First = this->Second = nullptr;
}

//------------------------------------------------------------------------------
void LayerArray::ReleaseGraphicsResources(vtkWindow* window)
{
  if (!window || window != this->Window.GetPointer())
  {
    return; // another window's resources, or none: the array lives in its own
  }
  if (this->Handle)
  {
    this->Object->ReleaseGraphicsResources(window); // frees its unit, not the texture
    static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
    glDeleteTextures(1, &this->Handle);
  }
  this->Handle = 0;
  this->UploadedAt = 0;
}
} // namespace planetshading

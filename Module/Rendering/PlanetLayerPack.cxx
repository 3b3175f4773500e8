#include "PlanetLayerPack.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindow.h"

#include <algorithm>

namespace planetshading
{
//------------------------------------------------------------------------------
vtkUnsignedCharArray* EightBitScalars(vtkImageData* image)
{
  return image ? vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars()) : nullptr;
}

vtkMTimeType ChangedAt(vtkTexture* texture)
{
  vtkImageData* image = texture->GetInput();
  return std::max(texture->GetMTime(), image ? image->GetMTime() : 0);
}

//------------------------------------------------------------------------------
void CopySampling(vtkTexture* from, vtkTexture* to)
{
  to->SetInterpolate(from->GetInterpolate());
  to->SetMipmap(from->GetMipmap());
  // VTK 9.1's wrap mode (Repeat and EdgeClamp are its old two-valued views).
  to->SetWrap(from->GetWrap());
  to->SetBorderColor(from->GetBorderColor());
  to->SetMaximumAnisotropicFiltering(from->GetMaximumAnisotropicFiltering());
}

bool SameSampling(vtkTexture* a, vtkTexture* b)
{
  // The border colour is sampled only with ClampToBorder.
  const float* ca = a->GetBorderColor();
  const float* cb = b->GetBorderColor();
  const bool sameBorder = a->GetWrap() != vtkTexture::ClampToBorder || std::equal(ca, ca + 4, cb);
  return a->GetInterpolate() == b->GetInterpolate() && a->GetMipmap() == b->GetMipmap() &&
    a->GetWrap() == b->GetWrap() && sameBorder &&
    a->GetMaximumAnisotropicFiltering() == b->GetMaximumAnisotropicFiltering();
}

//------------------------------------------------------------------------------
vtkTexture* LayerPack::Update(vtkTexture* colour, vtkTexture* mask, std::string& why)
{
  vtkImageData* c = colour ? colour->GetInput() : nullptr;
  vtkImageData* m = mask ? mask->GetInput() : nullptr;
  vtkUnsignedCharArray* cs = EightBitScalars(c);
  vtkUnsignedCharArray* ms = EightBitScalars(m);
  int cd[3] = { 0, 0, 0 }, md[3] = { 0, 0, 0 };
  if (c && m)
  {
    c->GetDimensions(cd);
    m->GetDimensions(md);
  }
  if (!cs || !ms)
  {
    why = "an image is not 8-bit";
  }
  else if (cs->GetNumberOfComponents() != 1 && cs->GetNumberOfComponents() != 3)
  {
    why = "the colour image has " + std::to_string(cs->GetNumberOfComponents()) +
      " components (its own alpha)";
  }
  else if (cd[0] != md[0] || cd[1] != md[1] || cd[2] != md[2])
  {
    why = "the sizes differ";
  }
  else
  {
    why.clear();
  }
  if (!why.empty())
  {
    this->Packed = nullptr;
    return nullptr;
  }
  if (!this->Packed || this->IsStale(colour, mask))
  {
    this->Build(c, m);
    if (!this->Packed)
    {
      this->Packed = vtkSmartPointer<vtkTexture>::New();
      this->Packed->SetInputData(this->Image);
    }
    this->Packed->Modified(); // new pixels: VTK uploads them again
    this->ColourSource = colour;
    this->MaskSource = mask;
  }
  // Sampled as the colour layer is (sRGB colour, linear alpha).
  this->Packed->SetUseSRGBColorSpace(colour->GetUseSRGBColorSpace());
  CopySampling(colour, this->Packed);
  this->BuiltAt = this->Packed->GetMTime();
  return this->Packed;
}

//------------------------------------------------------------------------------
bool LayerPack::IsStale(vtkTexture* colour, vtkTexture* mask) const
{
  return colour != this->ColourSource || mask != this->MaskSource ||
    ChangedAt(colour) > this->BuiltAt || ChangedAt(mask) > this->BuiltAt;
}

//------------------------------------------------------------------------------
void LayerPack::Build(vtkImageData* colour, vtkImageData* mask)
{
  vtkUnsignedCharArray* cs = EightBitScalars(colour);
  vtkUnsignedCharArray* ms = EightBitScalars(mask);
  const int cn = cs->GetNumberOfComponents(), mn = ms->GetNumberOfComponents();
  this->Image->SetDimensions(colour->GetDimensions());
  this->Image->SetOrigin(colour->GetOrigin());
  this->Image->SetSpacing(colour->GetSpacing());
  this->Image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<unsigned char*>(this->Image->GetScalarPointer());
  const unsigned char* c = cs->GetPointer(0);
  const unsigned char* m = ms->GetPointer(0);
  const vtkIdType n = cs->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      out[4 * i + k] = c[cn * i + (cn == 3 ? k : 0)]; // a grey image: the same value thrice
    }
    out[4 * i + 3] = m[mn * i];
  }
  this->Image->Modified();
}

//------------------------------------------------------------------------------
void LayerPack::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Packed)
  {
    this->Packed->ReleaseGraphicsResources(window);
  }
}
} // namespace planetshading

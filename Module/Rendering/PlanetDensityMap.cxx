#include "PlanetDensityMap.h"

#include "PlanetLayerPack.h" // CopySampling, EightBitScalars, ChangedAt

#include "vtkUnsignedCharArray.h"
#include "vtkWindow.h"

#include <algorithm>
#include <cmath>

namespace planetshading
{
//------------------------------------------------------------------------------
vtkTexture* DensityMap::Update(vtkTexture* texture, Source source)
{
  vtkImageData* image = texture ? texture->GetInput() : nullptr;
  vtkUnsignedCharArray* scalars = EightBitScalars(image);
  if (!scalars || (source == ALPHA && scalars->GetNumberOfComponents() != 4))
  {
    this->Map = nullptr;
    return nullptr;
  }
  const vtkMTimeType changed = ChangedAt(texture);
  if (!this->Map || texture != this->From || source != this->BuiltFrom || changed > this->BuiltAt)
  {
    this->Build(image, source);
    if (!this->Map)
    {
      this->Map = vtkSmartPointer<vtkTexture>::New();
      this->Map->SetInputData(this->Image);
    }
    this->Map->Modified(); // new values: VTK uploads them again
    this->From = texture;
    this->BuiltFrom = source;
  }
  // Linear data, sampled as the source is.
  this->Map->SetUseSRGBColorSpace(false);
  CopySampling(texture, this->Map);
  this->BuiltAt = this->Map->GetMTime();
  return this->Map;
}

//------------------------------------------------------------------------------
void DensityMap::Build(vtkImageData* image, Source source)
{
  vtkUnsignedCharArray* scalars = EightBitScalars(image);
  const int n = scalars->GetNumberOfComponents();
  this->Image->SetDimensions(image->GetDimensions());
  this->Image->SetOrigin(image->GetOrigin());
  this->Image->SetSpacing(image->GetSpacing());
  this->Image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* out = static_cast<unsigned char*>(this->Image->GetScalarPointer());
  const unsigned char* in = scalars->GetPointer(0);
  const vtkIdType texels = scalars->GetNumberOfTuples();
  for (vtkIdType i = 0; i < texels; ++i)
  {
    const unsigned char* t = in + n * i;
    if (source == FIRST_CHANNEL || n < 3)
    {
      out[i] = t[0];
    }
    else if (source == ALPHA)
    {
      out[i] = t[3];
    }
    else // the Rec. 709 luminance of the stored values, as the shader weighs them
    {
      out[i] = static_cast<unsigned char>(
        std::lround(std::min(255.0, 0.2126 * t[0] + 0.7152 * t[1] + 0.0722 * t[2])));
    }
  }
  this->Image->Modified();
}

//------------------------------------------------------------------------------
void DensityMap::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Map)
  {
    this->Map->ReleaseGraphicsResources(window);
  }
}
} // namespace planetshading

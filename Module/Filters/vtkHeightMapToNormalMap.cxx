#include "vtkHeightMapToNormalMap.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHeightMapToNormalMap);

//------------------------------------------------------------------------------
int vtkHeightMapToNormalMap::RequestInformation(vtkInformation*, vtkInformationVector**,
                                                vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0),
                                              this->OutputFloat ? VTK_FLOAT : VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHeightMapToNormalMap::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                         vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  int dims[3];
  input->GetDimensions(dims);
  if (!scalars || dims[0] < 2 || dims[1] < 2 || dims[2] != 1)
  {
    vtkErrorMacro("Need a 2D image of at least 2x2 with point scalars (got "
                  << dims[0] << "x" << dims[1] << "x" << dims[2] << (scalars ? "" : ", no scalars")
                  << ").");
    return 0;
  }
  const int w = dims[0], h = dims[1];
  const int nc = scalars->GetNumberOfComponents();
  // Heights in planet radii. Integer images map their full range to 1.
  const double range = scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE
    ? 1.0
    : scalars->GetDataTypeMax();
  std::vector<double> height(static_cast<std::size_t>(w) * h);
  vtkSMPTools::For(0, static_cast<vtkIdType>(height.size()),
                   [&](vtkIdType b, vtkIdType e)
                   {
                     for (vtkIdType i = b; i < e; ++i)
                     {
                       double value = scalars->GetComponent(i, 0);
                       if (nc >= 3)
                       {
                         value = 0.2126 * value + 0.7152 * scalars->GetComponent(i, 1) +
                           0.0722 * scalars->GetComponent(i, 2);
                       }
                       height[i] = value / range * this->HeightScale;
                     }
                   });

  output->SetExtent(input->GetExtent());
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  vtkSmartPointer<vtkDataArray> out;
  if (this->OutputFloat)
  {
    out = vtkSmartPointer<vtkFloatArray>::New();
  }
  else
  {
    out = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  out->SetName("Normals");
  out->SetNumberOfComponents(3);
  out->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  const double northSouth = M_PI / h; // texel height in radii
  vtkSMPTools::For(
    0, h,
    [&](vtkIdType jb, vtkIdType je)
    {
      for (vtkIdType j = jb; j < je; ++j)
      {
        const double latitude = ((j + 0.5) / h - 0.5) * M_PI;
        const double eastWest =
          2.0 * M_PI / w * std::max(std::cos(latitude), this->MinimumCosLatitude);
        const vtkIdType jn = std::min<vtkIdType>(j + 1, h - 1), js = std::max<vtkIdType>(j - 1, 0);
        for (int i = 0; i < w; ++i)
        {
          const int ie = (i + 1) % w, iw = (i + w - 1) % w;
          const double dhdx = (height[j * w + ie] - height[j * w + iw]) / (2.0 * eastWest);
          const double dhdy = (height[jn * w + i] - height[js * w + i]) / ((jn - js) * northSouth);
          const glm::dvec3 n = glm::normalize(glm::dvec3(-dhdx, -dhdy, 1.0));
          const vtkIdType t = j * w + i;
          if (this->OutputFloat)
          {
            out->SetTuple3(t, n.x, n.y, n.z);
          }
          else
          {
            // 128 + 127 n: the flat normal is exactly (128, 128, 255).
            out->SetTuple3(t, std::round(128.0 + 127.0 * n.x), std::round(128.0 + 127.0 * n.y),
                           std::round(128.0 + 127.0 * n.z));
          }
        }
      }
    });
  output->GetPointData()->SetScalars(out);
  return 1;
}

//------------------------------------------------------------------------------
void vtkHeightMapToNormalMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "MinimumCosLatitude: " << this->MinimumCosLatitude << "\n";
  os << indent << "OutputFloat: " << (this->OutputFloat ? "On" : "Off") << "\n";
}

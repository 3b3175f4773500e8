#include "vtkPlanetFieldToImage.h"

#include "vtkBoundingBox.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPlanetFieldToImage);

namespace
{
constexpr double kDegree = 3.14159265358979323846 / 180.0;

/// One image row at a time: the field at the mesh's point closest to each
/// pixel's direction, mapped to 0..255.
struct Resample
{
  vtkDataSet* Mesh;
  vtkStaticCellLocator* Locator;
  vtkDataArray* Values;
  bool CellValues;
  int Width, Height;
  double Radius, LonLeft, LonAtX, Low, Scale;
  unsigned char Nan;
  unsigned char* Out;
  vtkSMPThreadLocalObject<vtkGenericCell> Cell;
  vtkSMPThreadLocal<std::vector<double>> Weights;

  unsigned char Level(double v) const
  {
    if (std::isnan(v))
    {
      return this->Nan;
    }
    const double level = std::round((v - this->Low) * this->Scale);
    return static_cast<unsigned char>(std::min(255.0, std::max(0.0, level)));
  }

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd)
  {
    vtkGenericCell* cell = this->Cell.Local();
    std::vector<double>& weights = this->Weights.Local();
    weights.resize(std::max(8, this->Mesh->GetMaxCellSize()));
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      const double lat = (-90.0 + 180.0 * (j + 0.5) / this->Height) * kDegree;
      for (int i = 0; i < this->Width; ++i)
      {
        const double lon = this->LonLeft + 360.0 * (i + 0.5) / this->Width - this->LonAtX;
        const double x[3] = { this->Radius * std::cos(lat) * std::cos(lon * kDegree),
          this->Radius * std::cos(lat) * std::sin(lon * kDegree), this->Radius * std::sin(lat) };
        double closest[3], dist2 = 0.0;
        vtkIdType cellId = -1;
        int subId = 0;
        this->Locator->FindClosestPoint(x, closest, cell, cellId, subId, dist2);
        double value = std::nan("");
        if (cellId >= 0 && this->CellValues)
        {
          value = this->Values->GetComponent(cellId, 0);
        }
        else if (cellId >= 0)
        {
          double pcoords[3], d2 = 0.0;
          this->Mesh->GetCell(cellId, cell);
          cell->EvaluatePosition(closest, nullptr, subId, pcoords, d2, weights.data());
          value = 0.0;
          for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
          {
            value += weights[k] * this->Values->GetComponent(cell->GetPointId(k), 0);
          }
        }
        this->Out[j * this->Width + i] = this->Level(value);
      }
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkPlanetFieldToImage::vtkPlanetFieldToImage()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
int vtkPlanetFieldToImage::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkPlanetFieldToImage::RequestInformation(vtkInformation*, vtkInformationVector**,
                                              vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPlanetFieldToImage::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPlanetFieldToImage::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkDataSet* mesh = vtkDataSet::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* values = this->GetInputArrayToProcess(0, inputVector, association);
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no cells to resample.");
    return 1;
  }
  if (!values)
  {
    vtkInformation* request = this->GetInputArrayInformation(0);
    const char* name = request && request->Has(vtkDataObject::FIELD_NAME())
      ? request->Get(vtkDataObject::FIELD_NAME())
      : nullptr;
    vtkErrorMacro("The input has no array " << (name ? name : "(none chosen)")
                  << " to resample (SetInputArrayToProcess).");
    return 1;
  }
  const bool cellValues = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  double bounds[6];
  mesh->GetBounds(bounds);
  const vtkBoundingBox box(bounds);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  // A dataset builds its cell structures on the first GetCell: before the threads.
  vtkNew<vtkGenericCell> first;
  mesh->GetCell(0, first);

  image->SetDimensions(this->Width, this->Height, 1);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  image->GetPointData()->GetScalars()->SetName(values->GetName());
  const double span = this->ValueRange[1] - this->ValueRange[0];
  Resample resample{ mesh, locator, values, cellValues, this->Width, this->Height,
    0.5 * box.GetMaxLength(), this->LongitudeAtLeft, this->LongitudeAtX, this->ValueRange[0],
    span != 0.0 ? 255.0 / span : 0.0, static_cast<unsigned char>(this->NanValue),
    static_cast<unsigned char*>(image->GetScalarPointer()) };
  // Rows in slices, a progress event after each.
  const int slices = std::min(this->Height, 16);
  for (int s = 0; s < slices; ++s)
  {
    vtkSMPTools::For(static_cast<vtkIdType>(s) * this->Height / slices,
                     static_cast<vtkIdType>(s + 1) * this->Height / slices, resample);
    this->UpdateProgress(static_cast<double>(s + 1) / slices);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPlanetFieldToImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "ValueRange: (" << this->ValueRange[0] << ", " << this->ValueRange[1] << ")\n";
  os << indent << "NanValue: " << this->NanValue << "\n";
  os << indent << "LongitudeAtLeft: " << this->LongitudeAtLeft << "\n";
  os << indent << "LongitudeAtX: " << this->LongitudeAtX << "\n";
}

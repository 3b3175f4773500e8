#include "PlanetDataColors.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkLookupTable.h"

namespace planetshading
{
namespace
{
/// Makes `copy` (a copy of its table) transparent where asked; the warning
/// names what it cannot make transparent.
std::string MakeTransparent(vtkScalarsToColors* copy, bool nan, bool outside)
{
  std::string cannot;
  if (auto* lut = vtkLookupTable::SafeDownCast(copy))
  {
    if (nan)
    {
      double rgba[4];
      lut->GetNanColor(rgba);
      lut->SetNanColor(rgba[0], rgba[1], rgba[2], 0.0);
    }
    if (outside)
    {
      lut->UseBelowRangeColorOn();
      lut->UseAboveRangeColorOn();
      lut->SetBelowRangeColor(0.0, 0.0, 0.0, 0.0);
      lut->SetAboveRangeColor(0.0, 0.0, 0.0, 0.0);
    }
    // The table's special entries (NaN, below, above) after its colours:
    // mapping reads them from there (Build would remake the colours).
    lut->BuildSpecialColors();
    return cannot;
  }
  // A discretized colour transfer function maps through its own lookup
  // table, which takes the NaN opacity (its continuous mapping does not).
  auto* ctf = vtkDiscretizableColorTransferFunction::SafeDownCast(copy);
  if (ctf && nan)
  {
    ctf->SetNanOpacity(0.0);
    ctf->Build();
  }
  if (!ctf && nan)
  {
    cannot = "NaN";
  }
  if (outside)
  {
    cannot += std::string(cannot.empty() ? "" : " and ") + "values outside the scalar range";
  }
  return cannot.empty() ? cannot
                        : cannot + " stay opaque in the data layer: its " + copy->GetClassName() +
      " cannot make them transparent (a vtkLookupTable can)";
}
/**
 * A copy of `table`. For NaN a continuous colour transfer function is copied
 * as a discretized one of kContinuousSamples values (within a quarter of a
 * display level of it for any table whose colours change by at most 255
 * levels over the range), whose lookup table can make NaN transparent.
 */
vtkSmartPointer<vtkScalarsToColors> CopyOf(vtkScalarsToColors* table, bool nan)
{
  const vtkIdType kContinuousSamples = 1024;
  auto* ctf = vtkColorTransferFunction::SafeDownCast(table);
  auto* discretizable = vtkDiscretizableColorTransferFunction::SafeDownCast(table);
  if (nan && ctf && (!discretizable || !discretizable->GetDiscretize()))
  {
    auto copy = vtkSmartPointer<vtkDiscretizableColorTransferFunction>::New();
    copy->DeepCopy(table);
    copy->DiscretizeOn();
    copy->SetNumberOfValues(kContinuousSamples);
    return copy;
  }
  auto copy = vtkSmartPointer<vtkScalarsToColors>::Take(table->NewInstance());
  copy->DeepCopy(table);
  // vtkDiscretizableColorTransferFunction::DeepCopy (and ParaView's
  // subclass) copies the nodes but not how the table is sampled, nor the
  // NaN colour: copied here, so the copy maps every value as the table does.
  if (discretizable)
  {
    auto* to = vtkDiscretizableColorTransferFunction::SafeDownCast(copy);
    to->SetDiscretize(discretizable->GetDiscretize());
    to->SetNumberOfValues(discretizable->GetNumberOfValues());
    to->SetNanColor(discretizable->GetNanColor());
    to->SetNanOpacity(discretizable->GetNanOpacity());
    to->SetUseAboveRangeColor(discretizable->GetUseAboveRangeColor());
    to->SetAboveRangeColor(discretizable->GetAboveRangeColor());
    to->SetUseBelowRangeColor(discretizable->GetUseBelowRangeColor());
    to->SetBelowRangeColor(discretizable->GetBelowRangeColor());
    to->Build();
  }
  return copy;
}
} // namespace

//------------------------------------------------------------------------------
vtkScalarsToColors* DataLookupTable::For(vtkScalarsToColors* table, bool nanTransparent,
                                         bool outsideTransparent, std::string& warning)
{
  warning.clear();
  if (!table || (!nanTransparent && !outsideTransparent))
  {
    this->Copy = nullptr;
    return table;
  }
  const bool stale = !this->Copy || this->Source != table ||
    table->GetMTime() > this->SourceTime || this->Nan != nanTransparent ||
    this->Outside != outsideTransparent;
  if (stale)
  {
    this->Copy = CopyOf(table, nanTransparent);
    this->Warning = MakeTransparent(this->Copy, nanTransparent, outsideTransparent);
    this->Source = table;
    this->SourceTime = table->GetMTime();
    this->Nan = nanTransparent;
    this->Outside = outsideTransparent;
  }
  warning = this->Warning;
  return this->Copy;
}
} // namespace planetshading

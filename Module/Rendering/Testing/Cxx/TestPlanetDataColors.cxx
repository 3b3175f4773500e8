// The data layer's lookup table (PlanetDataColors, no OpenGL): its copy maps
// every value as the user's table does, NaN to alpha 0, and (when asked, for a
// vtkLookupTable) values outside the range to alpha 0; the user's table is not
// changed. Tables: vtkLookupTable, a continuous vtkColorTransferFunction, and a
// discretized vtkDiscretizableColorTransferFunction (ParaView's kind, whose
// DeepCopy alone loses the discretization and the NaN colour).
#include "PlanetDataColors.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

/// RGBA of `values` through `table` over [0, 1].
vtkSmartPointer<vtkUnsignedCharArray> Map(vtkScalarsToColors* table, vtkDoubleArray* values)
{
  table->SetRange(0.0, 1.0);
  return vtkSmartPointer<vtkUnsignedCharArray>::Take(table->MapScalars(values, VTK_COLOR_MODE_MAP_SCALARS, -1));
}

/// Whether `copy` maps the values 0..1 (not NaN) to `table`'s colours, and NaN (the last value) to alpha 0.
void Compare(const char* name, vtkScalarsToColors* table, vtkScalarsToColors* copy, vtkDoubleArray* values)
{
  auto a = Map(table, values), b = Map(copy, values);
  int differ = 0;
  const vtkIdType n = values->GetNumberOfTuples();
  for (vtkIdType i = 0; i + 1 < n; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      differ += a->GetValue(4 * i + k) != b->GetValue(4 * i + k);
    }
  }
  Expect(copy != table && differ == 0,
    std::string(name) + ": the copy maps " + std::to_string(n - 1) + " values to the same colours (" +
      std::to_string(differ) + " differ)");
  Expect(b->GetValue(4 * (n - 1) + 3) == 0 && a->GetValue(4 * (n - 1) + 3) == 255,
    std::string(name) + ": NaN transparent in the copy, opaque in the user's table");
}
} // namespace

int TestPlanetDataColors(int, char*[])
{
  vtkNew<vtkDoubleArray> values;
  for (int i = 0; i <= 100; ++i)
  {
    values->InsertNextValue(i / 100.0);
  }
  values->InsertNextValue(std::numeric_limits<double>::quiet_NaN());
  std::string warning;

  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(16);
  lut->Build();
  planetshading::DataLookupTable forLut;
  Compare("vtkLookupTable", lut, forLut.For(lut, true, false, warning), values);
  Expect(warning.empty(), "vtkLookupTable: no warning");

  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  ctf->AddRGBPoint(1.0, 0.9, 0.2, 0.1);
  planetshading::DataLookupTable forCtf;
  vtkScalarsToColors* ctfCopy = forCtf.For(ctf, true, false, warning);
  auto continuous = Map(ctf, values), sampled = Map(ctfCopy, values);
  int worst = 0;
  for (vtkIdType i = 0; i + 1 < values->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(continuous->GetValue(4 * i + k) - sampled->GetValue(4 * i + k)));
    }
  }
  Expect(worst <= 1, "vtkColorTransferFunction: the copy (sampled at 1024 values) within 1 level of it (" +
      std::to_string(worst) + ")");
  Expect(sampled->GetValue(4 * (values->GetNumberOfTuples() - 1) + 3) == 0,
    "vtkColorTransferFunction: NaN transparent in the copy");

  vtkNew<vtkDiscretizableColorTransferFunction> discrete;
  discrete->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  discrete->AddRGBPoint(1.0, 0.9, 0.2, 0.1);
  discrete->DiscretizeOn();
  discrete->SetNumberOfValues(7);
  discrete->SetNanColor(1.0, 1.0, 0.0);
  discrete->Build();
  planetshading::DataLookupTable forDiscrete;
  vtkScalarsToColors* discreteCopy = forDiscrete.For(discrete, true, false, warning);
  Compare("vtkDiscretizableColorTransferFunction (7 values)", discrete, discreteCopy, values);
  Expect(discrete->GetNanOpacity() == 1.0, "the user's table keeps its NaN opacity");

  // Outside the range.
  planetshading::DataLookupTable outside;
  vtkNew<vtkDoubleArray> beyond;
  beyond->InsertNextValue(-0.5);
  beyond->InsertNextValue(0.5);
  beyond->InsertNextValue(1.5);
  auto clipped = Map(outside.For(lut, false, true, warning), beyond);
  Expect(clipped->GetValue(3) == 0 && clipped->GetValue(7) == 255 && clipped->GetValue(11) == 0,
    "vtkLookupTable, transparent outside the range: below and above transparent, inside opaque");
  Expect(!lut->GetUseAboveRangeColor() && !lut->GetUseBelowRangeColor(), "the user's table is not changed");
  outside.For(ctf, false, true, warning);
  Expect(warning.find("values outside the scalar range stay opaque") != std::string::npos,
    "a colour transfer function cannot: it says so (" + warning + ")");
  Expect(forLut.For(lut, false, false, warning) == lut.Get(), "nothing asked: the user's own table");
  return failures == 0 ? 0 : 1;
}

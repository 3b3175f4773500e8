// vtkHeightMapToNormalMap on analytic height fields whose normals are known:
// h = A sin(2 pi k u) (east-west slope A k cos(2 pi k u) / cos(lat), growing
// towards the poles as texels shrink) and h = C sin(lat) (north-south slope
// C cos(lat)); tangent-space normal n = normalize(-dh/dx, -dh/dy, 1).
#include "vtkHeightMapToNormalMap.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>
#include <iostream>

namespace
{
vtkSmartPointer<vtkImageData> Field(int w, int h, const std::function<double(double, double)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_DOUBLE, 1);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double u = double(i) / w, lat = ((j + 0.5) / h - 0.5) * M_PI;
      image->SetScalarComponentFromDouble(i, j, 0, 0, f(u, lat));
    }
  }
  return image;
}

double WorstError(vtkImageData* out, int w, int h,
                  const std::function<void(double, double, double[3])>& expected)
{
  double worst = 0;
  for (int j = 0; j < h; ++j)
  {
    const double lat = ((j + 0.5) / h - 0.5) * M_PI;
    if (std::abs(lat) > 75.0 * M_PI / 180.0)
    {
      continue; // one-sided differences and the clamp near the poles
    }
    for (int i = 0; i < w; ++i)
    {
      double e[3];
      expected(double(i) / w, lat, e);
      const double len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(out->GetScalarComponentAsDouble(i, j, 0, c) - e[c] / len));
      }
    }
  }
  return worst;
}
} // namespace

int TestHeightMapToNormalMap(int, char*[])
{
  int failures = 0;
  const int w = 512, h = 256;
  const double A = 0.02, k = 4, C = 0.05, scale = 1.0;

  vtkNew<vtkHeightMapToNormalMap> filter;
  filter->SetHeightScale(scale);
  filter->OutputFloatOn();
  filter->SetInputData(
    Field(w, h, [&](double u, double) { return A * std::sin(2 * M_PI * k * u); }));
  filter->Update();
  const double eastWest = WorstError(filter->GetOutput(), w, h,
                                     [&](double u, double lat, double n[3])
                                     {
                                       n[0] = -A * k * std::cos(2 * M_PI * k * u) / std::cos(lat);
                                       n[1] = 0;
                                       n[2] = 1;
                                     });
  filter->SetInputData(Field(w, h, [&](double, double lat) { return C * std::sin(lat); }));
  filter->Update();
  const double northSouth = WorstError(filter->GetOutput(), w, h,
                                       [&](double, double lat, double n[3])
                                       {
                                         n[0] = 0;
                                         n[1] = -C * std::cos(lat);
                                         n[2] = 1;
                                       });
  std::cout << "worst component error: east-west " << eastWest << ", north-south " << northSouth
            << "\n";
  // Central differences: relative error ~ (2 pi k / w)^2 / 6 = 4e-4 of the slope.
  if (!(eastWest < 2e-4 && northSouth < 2e-4))
  {
    std::cerr << "FAILED: normals of the analytic height fields\n";
    ++failures;
  }

  // Unsigned char output: flat is exactly (128, 128, 255), as the mapper decodes it.
  vtkNew<vtkHeightMapToNormalMap> bytes;
  bytes->SetInputData(Field(8, 4, [](double, double) { return 0.3; }));
  bytes->Update();
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(bytes->GetOutput()->GetPointData()->GetScalars());
  if (!rgb || rgb->GetNumberOfComponents() != 3 || rgb->GetValue(0) != 128 ||
      rgb->GetValue(1) != 128 || rgb->GetValue(2) != 255)
  {
    std::cerr << "FAILED: a flat height field gives (128, 128, 255)\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

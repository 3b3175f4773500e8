// Image comparison for the PlanetShading tests. Unlike a bare
// vtkRegressionTestImage, a test without a -V baseline fails instead of
// passing as NOT_RUN, so no image test can pass by accident.
#ifndef PlanetRegressionTest_h
#define PlanetRegressionTest_h

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace planet_test
{
inline bool HasBaselineArgument(int argc, char* argv[])
{
  for (int i = 0; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-V") == 0)
    {
      return true;
    }
  }
  return false;
}

/// EXIT_SUCCESS when the window matches its baseline (9.1's summed-pixel
/// error below `threshold`), EXIT_FAILURE otherwise or when no baseline is given.
inline int CompareWithBaseline(int argc, char* argv[], vtkRenderWindow* win,
                               double threshold = 0.15)
{
  if (!HasBaselineArgument(argc, argv))
  {
    std::cerr << "FAILED: no -V baseline given: an image test must compare against one.\n";
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTester::Test(argc, argv, win, threshold);
  if (result == vtkRegressionTester::DO_INTERACTOR && win->GetInteractor())
  {
    win->GetInteractor()->Start();
    return EXIT_SUCCESS;
  }
  return result == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace planet_test

#endif

// PlanetViewer's textures: the bundled (or --textures) images read with a
// message naming the file when one is missing, truncated or unreadable, and
// the small image operations the layers need.
#ifndef ViewerTextures_h
#define ViewerTextures_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <string>

namespace planetviewer
{
/// Whether a JPEG file has its end-of-image marker (other files pass).
bool JPEGLooksComplete(const std::string& file);

/// Reads an image or throws with the file name and what was expected.
vtkSmartPointer<vtkImageData> ReadTexture(const std::string& dir, const std::string& name,
                                          const std::string& what);

/// An RGB image with a grey image as its alpha (scaled to its size).
vtkSmartPointer<vtkImageData> WithAlpha(vtkImageData* rgb, vtkImageData* grey);

/// A texture of `image`.
vtkSmartPointer<vtkTexture> MakeTexture(vtkImageData* image);
} // namespace planetviewer

#endif

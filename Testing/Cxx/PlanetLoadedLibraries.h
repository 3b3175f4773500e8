// The shared libraries a process has mapped whose file names contain one of a
// set of names: how the Filters and Astronomy tests show that they run without
// an OpenGL library (Linux's /proc/self/maps; elsewhere the list is empty and
// Readable() false).
#ifndef PlanetLoadedLibraries_h
#define PlanetLoadedLibraries_h

#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace planettest
{
/// Whether this system lists a process's mapped files (/proc/self/maps).
inline bool LoadedLibrariesReadable()
{
  std::ifstream maps("/proc/self/maps");
  return static_cast<bool>(maps);
}

/// Mapped files whose base name contains one of `names`, each listed once.
inline std::set<std::string> LoadedLibrariesNamed(const std::vector<std::string>& names)
{
  std::set<std::string> found;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
  {
    const std::size_t slash = line.rfind('/');
    if (slash == std::string::npos)
    {
      continue;
    }
    const std::string base = line.substr(slash + 1);
    for (const std::string& name : names)
    {
      if (base.find(name) != std::string::npos)
      {
        found.insert(line.substr(line.find('/')));
      }
    }
  }
  return found;
}

/// The names of OpenGL and of VTK's and PlanetShading's OpenGL rendering.
inline std::vector<std::string> OpenGLLibraryNames()
{
  return { "libGL.", "libGLX", "libOpenGL", "libEGL", "libGLdispatch", "vtkRenderingOpenGL2",
    "PlanetShadingRendering" };
}
}

#endif

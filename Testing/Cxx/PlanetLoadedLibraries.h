// The shared libraries a process has mapped whose file names contain one of a
// set of names: how the Filters and Astronomy tests show that they run without
// an OpenGL library (Linux's /proc/self/maps; elsewhere the list is empty and
// Readable() false).
#ifndef PlanetLoadedLibraries_h
#define PlanetLoadedLibraries_h

#include <fstream>
#include <iostream>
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

/**
 * The failures, each printed, of a process that must run without OpenGL:
 * an OpenGL library or rendering module mapped, the mapped files not
 * listable, or `own` (a library the process does load) not seen among them.
 */
inline int CountOpenGLLoaded(const std::string& who, const std::string& own)
{
  if (!LoadedLibrariesReadable())
  {
    std::cerr << "FAILED: /proc/self/maps is not readable: cannot list the loaded libraries\n";
    return 1;
  }
  int failures = 0;
  for (const std::string& library : LoadedLibrariesNamed(OpenGLLibraryNames()))
  {
    std::cerr << "FAILED: " << who << " loaded " << library << "\n";
    ++failures;
  }
  // The check itself sees a library that is loaded.
  if (LoadedLibrariesNamed({ own }).empty())
  {
    std::cerr << "FAILED: " << own << " is not in the list of loaded libraries\n";
    ++failures;
  }
  return failures;
}
}

#endif

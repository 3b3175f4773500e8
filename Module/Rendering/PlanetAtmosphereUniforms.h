// The atmosphere's shader uniforms (planetAtm*), shared by vtkPlanetMapper's
// aerial perspective and vtkPlanetAtmosphereMapper's sky shell (a private
// unit of the module).
#ifndef PlanetAtmosphereUniforms_h
#define PlanetAtmosphereUniforms_h

class vtkActor;
class vtkLight;
class vtkPlanetAtmosphere;
class vtkRenderer;
class vtkShaderProgram;

namespace planetshading
{
/**
 * Uploads the atmosphere's parameters in planet radii, the sun (`sun` when
 * given and on, else the renderer's first switched-on light, in the actor's
 * model frame) and the
 * camera (in planet radii of the actor's model frame), if the program uses
 * them. The sun's colour is 0 when no light is on.
 */
void SetAtmosphereUniforms(vtkShaderProgram* program, vtkPlanetAtmosphere* atmosphere,
                           vtkRenderer* renderer, vtkActor* actor, vtkLight* sun = nullptr);
} // namespace planetshading

#endif

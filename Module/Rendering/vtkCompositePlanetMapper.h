/**
 * @class   vtkCompositePlanetMapper
 * @brief   draws every polydata block of a composite dataset with the planet shading
 *
 * vtkCompositePlanetMapper is a vtkCompositePolyDataMapper2 whose block
 * helpers draw with vtkPlanetMapper's layers (day, night lights, clouds,
 * normal map, glint, cloud shadows, photometry, aerial perspective), so a
 * vtkMultiBlockDataSet or vtkPartitionedDataSetCollection of planet pieces,
 * such as a distributed pipeline or ParaView's geometry representation hands
 * its mapper, is drawn in one pass with block visibility, block opacity and
 * picking as VTK's composite mapper gives them. A single vtkPolyData input
 * works too and gives vtkPlanetMapper's image.
 *
 * The layers are the actor's property textures under vtkPlanetMapper's names
 * (vtkPlanetMapper::SetLayerTexture). The settings are those of the
 * vtkPlanetMapper returned by GetPlanetMapper(): set the night gain, the
 * photometry, the atmosphere and the rest there (it is never given an input
 * and draws nothing itself). SetPlanetMapper() shares one settings object
 * between mappers (a representation's full and level-of-detail mappers).
 *
 * Blocks are grouped as VTK groups them (by whether they have scalars,
 * normals and texture coordinates); within a group every block must have
 * what a layer needs (texture coordinates, tangent frames for the normal
 * map), else the layer is ignored with one warning that counts the blocks
 * lacking it. A warning that several groups give in one render (the
 * atmosphere's radius check, say) is reported once. Block colours replace the property's diffuse colour and so
 * tint the day layer, as scalar colours do on vtkPlanetMapper.
 *
 * @sa vtkPlanetMapper vtkTangentSpaceFilter vtkCompositePolyDataMapper2
 */

#ifndef vtkCompositePlanetMapper_h
#define vtkCompositePlanetMapper_h

#include "PlanetShadingRenderingModule.h" // for export macro
#include "vtkCompositePolyDataMapper2.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkPlanetMapper;

class PLANETSHADINGRENDERING_EXPORT vtkCompositePlanetMapper : public vtkCompositePolyDataMapper2
{
public:
  static vtkCompositePlanetMapper* New();
  vtkTypeMacro(vtkCompositePlanetMapper, vtkCompositePolyDataMapper2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The planet settings every block is drawn with (never null: setting null
   * restores a default vtkPlanetMapper).
   */
  vtkPlanetMapper* GetPlanetMapper() const;
  void SetPlanetMapper(vtkPlanetMapper* settings);
  ///@}

  /**
   * The layer keys of the last render, one per block group, separated by
   * "; " (see vtkPlanetMapper::GetLayerKey).
   */
  std::string GetLayerKey() const;

  /// Whether the last render drew `layer` in any block group.
  bool GetLayerUsed(int layer) const;

  /// Includes the settings' time (their array names decide what is uploaded).
  vtkMTimeType GetMTime() override;

  /// Draws the blocks (each group's warnings reported once per render).
  void Render(vtkRenderer* ren, vtkActor* act) override;

protected:
  vtkCompositePlanetMapper();
  ~vtkCompositePlanetMapper() override;

  vtkCompositeMapperHelper2* CreateHelper() override;

  vtkSmartPointer<vtkPlanetMapper> PlanetMapper;

private:
  friend class vtkCompositePlanetMapperHelper;
  struct vtkInternals; // this render's warnings
  std::unique_ptr<vtkInternals> Internals;

  vtkCompositePlanetMapper(const vtkCompositePlanetMapper&) = delete;
  void operator=(const vtkCompositePlanetMapper&) = delete;
};

#endif

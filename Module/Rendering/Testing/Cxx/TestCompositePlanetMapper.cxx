// vtkCompositePlanetMapper: a multiblock of planet pieces draws the pixels of
// vtkPlanetMapper on the whole mesh (within 1 level) with every layer (day,
// night, clouds, water glint, a normal map on the blocks' own tangent frames,
// cloud shadows) and with day and night in one array read, a single
// vtkPolyData input too; the settings object's
// parameters reach the blocks; block visibility hides a block; a block
// without tangent frames turns the normal map off with one warning that
// counts the blocks; a warning that two block groups give in one render is
// reported once; VTK's shift and scale of uploaded points changes nothing;
// and vtkPlanetMapper's error for a composite input names the composite
// mapper.
#include "PlanetTestScene.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePlanetMapper.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkTestErrorObserver.h"

namespace
{
using planet_test::Expect;

/// The cells of `mesh` whose first point has z >= 0 (north) or < 0 (south),
/// with all the points and their data.
vtkSmartPointer<vtkPolyData> Half(vtkPolyData* mesh, bool north)
{
  auto half = vtkSmartPointer<vtkPolyData>::New();
  half->DeepCopy(mesh);
  half->BuildLinks();
  for (vtkIdType c = 0; c < half->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    half->GetCellPoints(c, n, ids);
    double p[3];
    half->GetPoint(ids[0], p);
    if ((p[2] >= 0.0) != north)
    {
      half->DeleteCell(c);
    }
  }
  half->RemoveDeletedCells();
  return half;
}

struct Earth : planet_test::Scene
{
  Earth(int argc, char* argv[])
    : Scene(300, 300, 64)
  {
    Loaded = LoadEarth(argc, argv);
    auto water = planet_test::ReadImage(argc, argv, "Textures/earth_water.png");
    auto relief = planet_test::ReadImage(argc, argv, "Textures/moon_normal.png");
    Loaded = Loaded && water && relief;
    SetLayer(vtkPlanetMapper::SPECULAR_MASK, water);
    SetLayer(vtkPlanetMapper::NORMAL_MAP, relief);
    Actor->GetProperty()->SetSpecular(0.0);
    LookFrom(-20, 25);
    SunFrom(-60, 10);
    Mapper->SetCloudShadowStrength(0.8);
    Mapper->SetNightLightGain(1.5);
    Frames->Update();
    Whole = Frames->GetOutput();
    Blocks->SetNumberOfBlocks(2);
    Blocks->SetBlock(0, Half(Whole, true));
    Blocks->SetBlock(1, Half(Whole, false));
    Composite->SetInputDataObject(Blocks);
    Composite->SetPlanetMapper(Mapper); // the same settings as the single mapper
  }

  vtkSmartPointer<vtkImageData> DrawWith(vtkMapper* mapper)
  {
    Actor->SetMapper(mapper);
    return Capture();
  }

  bool Loaded = false;
  vtkPolyData* Whole = nullptr;
  vtkNew<vtkMultiBlockDataSet> Blocks;
  vtkNew<vtkCompositePlanetMapper> Composite;
};
} // namespace

int TestCompositePlanetMapper(int argc, char* argv[])
{
  Earth earth(argc, argv);
  if (!earth.Loaded)
  {
    return EXIT_FAILURE;
  }
  vtkIdType cells[2] = { vtkPolyData::SafeDownCast(earth.Blocks->GetBlock(0))->GetNumberOfCells(),
                         vtkPolyData::SafeDownCast(earth.Blocks->GetBlock(1))->GetNumberOfCells() };
  std::cout << "  blocks: " << cells[0] << " + " << cells[1] << " of "
            << earth.Whole->GetNumberOfCells() << " cells\n";
  Expect(cells[0] > 0 && cells[1] > 0 && cells[0] + cells[1] == earth.Whole->GetNumberOfCells(),
         "the two blocks split the sphere's cells");

  // 1. The same pixels as vtkPlanetMapper on the whole mesh.
  auto single = earth.DrawWith(earth.Mapper);
  const std::string singleKey = earth.Mapper->GetLayerKey();
  auto blocks = earth.DrawWith(earth.Composite);
  const std::string blockKey = earth.Composite->GetLayerKey();
  vtkIdType over = 0;
  const int worst = planet_test::MaxDifference(single, blocks, 1, &over);
  std::cout << "  single: " << singleKey << "\n  blocks: " << blockKey << "\n  largest difference "
            << worst << " levels, " << over << " values over 1\n";
  Expect(blockKey == singleKey, "the blocks are drawn with the single mapper's layer key");
  Expect(singleKey.find("normal") != std::string::npos &&
           singleKey.find("shadow") != std::string::npos,
         "the key has the normal map and the cloud shadows");
  Expect(worst <= 1, "2 blocks = vtkPlanetMapper on the whole mesh, within 1 level");
  Expect(earth.Composite->GetLayerUsed(vtkPlanetMapper::NORMAL_MAP),
         "the normal map is drawn on the blocks' tangent frames");

  // 2. One vtkPolyData into the composite mapper: the same image.
  vtkNew<vtkCompositePlanetMapper> plain;
  plain->SetInputData(earth.Whole);
  plain->SetPlanetMapper(earth.Mapper);
  auto plainImage = earth.DrawWith(plain);
  Expect(planet_test::MaxDifference(single, plainImage, 1) <= 1,
         "a single vtkPolyData input draws vtkPlanetMapper's image");

  // 3. The settings' uniforms reach the blocks.
  earth.Mapper->SetNightLightGain(0.0);
  auto dark = earth.DrawWith(earth.Composite);
  auto darkSingle = earth.DrawWith(earth.Mapper);
  Expect(planet_test::MaxDifference(dark, blocks, 4) > 4, "night gain 0 changes the blocks' image");
  Expect(planet_test::MaxDifference(dark, darkSingle, 1) <= 1, "... as it changes the single one");
  earth.Mapper->SetNightLightGain(1.5);

  // 4. Without the normal map and the cloud shadows, day and night share one
  //    array texture: the blocks' helpers bind it as the single mapper does.
  vtkSmartPointer<vtkTexture> relief = earth.Actor->GetProperty()->GetTexture(
    vtkPlanetMapper::GetTextureName(vtkPlanetMapper::NORMAL_MAP));
  vtkPlanetMapper::SetLayerTexture(earth.Actor->GetProperty(), vtkPlanetMapper::NORMAL_MAP,
                                   nullptr);
  earth.Mapper->SetCloudShadowStrength(0.0);
  auto arraySingle = earth.DrawWith(earth.Mapper);
  const std::string arrayKey = earth.Mapper->GetLayerKey();
  auto arrayBlocks = earth.DrawWith(earth.Composite);
  Expect(arrayKey.find("day's read") != std::string::npos &&
           earth.Composite->GetLayerKey() == arrayKey &&
           planet_test::MaxDifference(arrayBlocks, arraySingle, 1) <= 1,
         "day and night in one read: 2 blocks = the single mapper, within 1 level");
  vtkPlanetMapper::SetLayerTexture(earth.Actor->GetProperty(), vtkPlanetMapper::NORMAL_MAP, relief);
  earth.Mapper->SetCloudShadowStrength(0.8);

  // 5. Block visibility: the hidden southern block leaves background.
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  earth.Composite->SetCompositeDataDisplayAttributes(attributes);
  earth.Composite->SetBlockVisibility(2, false); // flat index: root 0, blocks 1 and 2
  auto north = earth.DrawWith(earth.Composite);
  vtkIdType changed = 0;
  planet_test::MaxDifference(north, blocks, 8, &changed);
  const unsigned char* south = planet_test::Pixel(north, 150, 60);
  std::cout << "  pixel (150, 60) with the south hidden: " << int(south[0]) << " " << int(south[1])
            << " " << int(south[2]) << "; " << changed << " values changed\n";
  Expect(changed > 1000 && south[0] + south[1] + south[2] == 0,
         "a hidden block is not drawn (background where the south was)");
  earth.Composite->RemoveBlockVisibilities();

  // 6. A block without tangent frames: no normal map, one warning counting blocks.
  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(earth.Blocks->GetBlock(1));
  bare->GetPointData()->RemoveArray("Tangents");
  earth.Blocks->SetBlock(1, bare);
  vtkNew<vtkTest::ErrorObserver> warnings;
  earth.Composite->AddObserver(vtkCommand::WarningEvent, warnings);
  earth.DrawWith(earth.Composite);
  const std::string warning = warnings->GetWarningMessage();
  std::cout << "  warning: " << warning << "\n";
  warnings->Clear();
  earth.DrawWith(earth.Composite);
  Expect(!warning.empty() && !warnings->GetWarning(), "one warning, not one per render");
  Expect(warning.find("normal map") != std::string::npos &&
           warning.find("(1 of 2 blocks)") != std::string::npos,
         "it names the normal map and counts the blocks without frames");
  Expect(!earth.Composite->GetLayerUsed(vtkPlanetMapper::NORMAL_MAP),
         "the normal map is off on that block group");

  // 7. Two block groups (VTK groups blocks by their arrays: one without
  // normals) with the same warning, the atmosphere's radius check: once.
  vtkNew<vtkPolyData> noNormals;
  noNormals->DeepCopy(earth.Blocks->GetBlock(0));
  noNormals->GetPointData()->SetNormals(nullptr);
  earth.Blocks->SetBlock(0, noNormals);
  vtkNew<vtkPlanetAtmosphere> air;
  air->SetModelRadius(3.0); // the blocks' radius is 1
  earth.Mapper->SetAtmosphere(air);
  vtkNew<vtkTest::ErrorObserver> groupWarnings;
  earth.Composite->AddObserver(vtkCommand::WarningEvent, groupWarnings);
  earth.DrawWith(earth.Composite);
  const std::string both = groupWarnings->GetWarningMessage();
  const std::string keys = earth.Composite->GetLayerKey();
  std::size_t radiusWarnings = 0;
  for (std::size_t at = both.find("The mesh's radius"); at != std::string::npos;
       at = both.find("The mesh's radius", at + 1))
  {
    ++radiusWarnings;
  }
  std::cout << "  two groups (" << keys << "): " << radiusWarnings << " radius warning(s)\n";
  Expect(keys.find("; ") != std::string::npos, "the blocks are drawn by two groups");
  Expect(radiusWarnings == 1, "a warning both groups give is reported once");
  earth.Mapper->SetAtmosphere(nullptr);

  // 8. VTK shifts and scales the points it uploads (a composite's helpers
  // always do, over all their blocks; a lone mapper when the points lie far
  // from the origin for their size, as ParaView's pieces of a distributed
  // planet): the shaders' model positions undo it, so the atmosphere, which
  // needs true positions, is the same on two halves as on the whole.
  vtkNew<vtkPlanetAtmosphere> air1; // ModelRadius 1, as the mesh
  earth.Mapper->SetAtmosphere(air1);
  auto wholeWithAir = earth.DrawWith(earth.Mapper);
  vtkNew<vtkMultiBlockDataSet> halves;
  halves->SetNumberOfBlocks(2);
  halves->SetBlock(0, Half(earth.Whole, true));
  halves->SetBlock(1, Half(earth.Whole, false));
  vtkNew<vtkCompositePlanetMapper> halvesMapper;
  halvesMapper->SetInputDataObject(halves);
  halvesMapper->SetPlanetMapper(earth.Mapper);
  auto halvesWithAir = earth.DrawWith(halvesMapper);
  vtkIdType airOver = 0;
  const int airWorst = planet_test::MaxDifference(wholeWithAir, halvesWithAir, 1, &airOver);
  std::cout << "  with the atmosphere, two shifted and scaled halves against the whole: largest "
            << "difference " << airWorst << " levels (" << airOver << " values over 1)\n";
  Expect(airWorst <= 1, "VTK's shift and scale of the uploaded points change nothing "
                        "(the atmosphere, within 1 level)");
  earth.Mapper->SetAtmosphere(nullptr);

  // 9. vtkPlanetMapper's error for a composite input names this mapper.
  vtkNew<vtkPlanetMapper> wrong;
  wrong->SetInputDataObject(earth.Blocks);
  vtkNew<vtkTest::ErrorObserver> errors;
  wrong->AddObserver(vtkCommand::ErrorEvent, errors);
  earth.DrawWith(wrong);
  Expect(errors->GetErrorMessage().find("vtkCompositePlanetMapper") != std::string::npos,
         "vtkPlanetMapper's composite-input error names vtkCompositePlanetMapper");
  return planet_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Packing the masks into their colour layers' alpha (vtkPlanetMapper's
// PackLayers, on by default): the packed Earth draws the pixels of the
// unpacked one (within 1 level) with two texture reads fewer, a source image
// changed after the first render changes the picture, the cloud shadows'
// density (in the night texture's alpha, or a one-channel map of its own)
// draws as the mask it is made of, and layers that cannot
// be packed without loss (different sizes, 16-bit masks, a colour image with
// its own alpha) stay separate.
#include "PlanetTestScene.h"

#include "vtkImageShrink3D.h"
#include "vtkUnsignedShortArray.h"

namespace
{
using planet_test::Expect;

bool Has(const std::string& key, const char* what)
{
  return key.find(what) != std::string::npos;
}

/// The Earth with every layer that has a mask: day + water mask (glint),
/// clouds + cloud mask, night lights; sun over the South Atlantic.
struct Earth : planet_test::Scene
{
  Earth(int argc, char* argv[])
    : Scene(300, 300, 64)
  {
    Day = planet_test::ReadImage(argc, argv, "Textures/earth_day.jpg");
    Water = planet_test::ReadImage(argc, argv, "Textures/earth_water.png");
    Clouds = planet_test::ReadImage(argc, argv, "Textures/earth_clouds.jpg");
    Mask = vtkSmartPointer<vtkImageData>::New();
    Mask->DeepCopy(Clouds);
    SetLayer(vtkPlanetMapper::DAY, Day);
    SetLayer(vtkPlanetMapper::SPECULAR_MASK, Water);
    Night = planet_test::ReadImage(argc, argv, "Textures/earth_night.jpg");
    SetLayer(vtkPlanetMapper::NIGHT, Night);
    SetLayer(vtkPlanetMapper::CLOUDS, Clouds);
    SetLayer(vtkPlanetMapper::CLOUD_MASK, Mask);
    Actor->GetProperty()->SetSpecular(0.0);
    LookFrom(-20, -5);
    SunFrom(-30, 0);
  }
  vtkSmartPointer<vtkImageData> Day, Water, Night, Clouds, Mask;

  vtkSmartPointer<vtkImageData> Draw(bool pack)
  {
    Mapper->SetPackLayers(pack);
    return Capture();
  }

  /// After a source image changed: the packed picture differs from the one
  /// `before` it and is the unpacked one. Returns the packed picture.
  vtkSmartPointer<vtkImageData> ExpectRedrawn(vtkImageData* before, const std::string& changed,
                                              const std::string& redrawn)
  {
    auto after = Draw(true);
    auto unpacked = Draw(false);
    Expect(planet_test::MaxDifference(after, before, 8) > 8, changed);
    Expect(planet_test::MaxDifference(after, unpacked, 1) <= 1, redrawn);
    return after;
  }
};
} // namespace

int TestPlanetLayerPacking(int argc, char* argv[])
{
  Earth earth(argc, argv);
  if (!earth.Day || !earth.Water || !earth.Night || !earth.Clouds)
  {
    return EXIT_FAILURE;
  }

  // 1. Packed and unpacked: the same pixels; the shader reads the alpha.
  auto unpacked = earth.Draw(false);
  const std::string unpackedKey = earth.Mapper->GetLayerKey();
  auto packed = earth.Draw(true);
  const std::string packedKey = earth.Mapper->GetLayerKey();
  vtkIdType over = 0;
  const int worst = planet_test::MaxDifference(packed, unpacked, 1, &over);
  std::cout << "  unpacked: " << unpackedKey << "\n  packed:   " << packedKey
            << "\n  largest difference " << worst << " levels\n";
  Expect(Has(unpackedKey, "clouds(mask)") && Has(unpackedKey, "glint(mask)"),
         "unpacked: the masks are textures of their own");
  Expect(Has(packedKey, "clouds(alpha)") && Has(packedKey, "glint(day alpha)"),
         "packed: both masks ride in their colour layers' alpha");
  Expect(worst <= 1, "packed = unpacked within 1 level");
  Expect(earth.Mapper->GetLayerUsed(vtkPlanetMapper::CLOUD_MASK) &&
           earth.Mapper->GetLayerUsed(vtkPlanetMapper::SPECULAR_MASK),
         "the packed masks still count as used layers");

  // 2. A source image changed after the first render changes the picture:
  //    no clouds where the mask is 0 (its southern half), as unpacked draws it.
  auto* m = static_cast<unsigned char*>(earth.Mask->GetScalarPointer());
  int dims[3];
  earth.Mask->GetDimensions(dims);
  for (int j = 0; j < dims[1] / 2; ++j)
  {
    std::fill(m + j * dims[0], m + (j + 1) * dims[0], 0);
  }
  earth.Mask->Modified();
  earth.ExpectRedrawn(packed, "changing the mask image after the first render changes the picture",
                      "the repacked mask draws as the unpacked one");

  // 3. The day colour and the city lights in one array texture (packed,
  //    without cloud shadows): each fragment reads the day layer where the
  //    sun is above the horizon, the night layer elsewhere; the terminator
  //    crosses the disc with city lights beyond it. The same pixels as the
  //    unpacked Earth's (two textures), everywhere, the band included (the
  //    layer is chosen per fragment, the mip level from the coordinates).
  earth.SunFrom(70, 0);
  auto dayNightUnpacked = earth.Draw(false);
  auto dayNight = earth.Draw(true);
  const std::string dayNightKey = earth.Mapper->GetLayerKey();
  const int worstDayNight = planet_test::MaxDifference(dayNight, dayNightUnpacked, 1);
  std::cout << "  day and night: " << dayNightKey << ": largest difference " << worstDayNight
            << " levels\n";
  Expect(Has(dayNightKey, "night(day's read)"), "packed: day and night in one read");
  Expect(worstDayNight <= 1, "day and night in one read = two textures, within 1 level");
  earth.Mapper->SetNightLightGain(0.0);
  Expect(planet_test::MaxDifference(earth.Draw(true), dayNight, 8) > 8,
         "the city lights show beyond the terminator (the array's night layer)");
  earth.Mapper->SetNightLightGain(1.0);
  // A night image changed after the first render: its northern half dark.
  vtkImageData* nightImage = earth.Night;
  auto* lights = static_cast<unsigned char*>(nightImage->GetScalarPointer());
  int nightDims[3];
  nightImage->GetDimensions(nightDims);
  const int rowBytes = nightDims[0] * nightImage->GetNumberOfScalarComponents();
  const std::vector<unsigned char> savedLights(lights, lights + rowBytes * nightDims[1]);
  std::fill(lights + rowBytes * (nightDims[1] / 2), lights + rowBytes * nightDims[1], 0);
  nightImage->Modified();
  earth.ExpectRedrawn(dayNight,
                      "changing the night image after the first render changes the picture",
                      "the re-uploaded array draws as the two textures");
  std::copy(savedLights.begin(), savedLights.end(), lights);
  nightImage->Modified();
  // An ambient term lights the day colour on the unlit side: two reads there.
  earth.Actor->GetProperty()->SetAmbient(0.05);
  auto ambientPacked = earth.Draw(true);
  const std::string ambientKey = earth.Mapper->GetLayerKey();
  Expect(!Has(ambientKey, "day's read") &&
           planet_test::MaxDifference(ambientPacked, earth.Draw(false), 1) <= 1,
         "an ambient term: day and night in textures of their own, as unpacked");
  earth.Actor->GetProperty()->SetAmbient(0.0);
  // A night image of another size cannot share the day's array.
  vtkNew<vtkImageShrink3D> half;
  half->SetInputData(nightImage);
  half->SetShrinkFactors(2, 2, 1);
  half->Update();
  earth.SetLayer(vtkPlanetMapper::NIGHT, half->GetOutput());
  earth.Draw(true);
  Expect(!Has(earth.Mapper->GetLayerKey(), "day's read"),
         "a night image of another size: day and night separate");
  earth.SetLayer(vtkPlanetMapper::NIGHT, nightImage);
  Expect(Has((earth.Draw(true), earth.Mapper->GetLayerKey()), "day's read"),
         "the same size again: one read");
  // Day and night alone: VTK binds no texture of its own then, and the
  // layers pass the texture coordinates on themselves.
  earth.SetLayer(vtkPlanetMapper::CLOUDS, nullptr);
  earth.SetLayer(vtkPlanetMapper::CLOUD_MASK, nullptr);
  earth.SetLayer(vtkPlanetMapper::SPECULAR_MASK, nullptr);
  auto aloneUnpacked = earth.Draw(false);
  auto alone = earth.Draw(true);
  Expect(earth.Mapper->GetLayerKey() == "day+night(day's read)|lights 3x1" &&
           planet_test::MaxDifference(alone, aloneUnpacked, 1) <= 1 &&
           planet_test::MaxDifference(alone, dayNight, 8) > 8,
         "day and night alone: one read, as the two textures draw them");
  earth.SetLayer(vtkPlanetMapper::SPECULAR_MASK, earth.Water);
  earth.SetLayer(vtkPlanetMapper::CLOUDS, earth.Clouds);
  earth.SetLayer(vtkPlanetMapper::CLOUD_MASK, earth.Mask);

  // 4. The cloud shadows, packed: their density rides in the night texture's
  //    alpha, and light 0's shadow shares the city lights' read (at the
  //    shadow caster on the lit side, at the point itself beyond). They draw
  //    as the shadows read from the mask (unpacked) within 1 level, except in
  //    the band along the terminator where a 2x2 pixel block holds lit and
  //    unlit pixels: there the read's mip level follows the jump between the
  //    two coordinates. The sun is placed so that the terminator crosses the
  //    disc, with city lights beyond it.
  auto noShadows = earth.Draw(true);
  earth.Mapper->SetCloudShadowStrength(0.8);
  auto shadowsUnpacked = earth.Draw(false);
  const std::string shadowsUnpackedKey = earth.Mapper->GetLayerKey();
  auto shadowsPacked = earth.Draw(true);
  const std::string shadowsPackedKey = earth.Mapper->GetLayerKey();
  int size[3];
  shadowsPacked->GetDimensions(size);
  const std::vector<char> band =
    planet_test::TerminatorBand(earth.Renderer, earth.Sun->GetPosition(), size[0], size[1], 2);
  std::vector<char> offBand(band.size());
  std::transform(band.begin(), band.end(), offBand.begin(), [](char b) { return !b; });
  vtkIdType bandPixels = std::count(band.begin(), band.end(), 1), overOnBand = 0;
  const int worstOffBand =
    planet_test::MaxDifference(shadowsPacked, shadowsUnpacked, 1, nullptr, &offBand);
  const int worstOnBand =
    planet_test::MaxDifference(shadowsPacked, shadowsUnpacked, 1, &overOnBand, &band);
  std::cout << "  shadows unpacked: " << shadowsUnpackedKey
            << "\n  shadows packed:   " << shadowsPackedKey << "\n  largest difference "
            << worstOffBand << " levels off the terminator band, " << worstOnBand << " on it ("
            << overOnBand << " of its " << bandPixels << " pixels' channels over 1 level)\n";
  Expect(Has(shadowsPackedKey, "cloud shadows(night alpha)") &&
           !Has(shadowsUnpackedKey, "cloud shadows(night alpha)"),
         "packed: the shadows' density in the night texture's alpha");
  Expect(bandPixels > 100, "the terminator crosses the view");
  Expect(worstOffBand <= 1,
         "shadows from the night alpha = shadows from the mask, within 1 "
         "level off the terminator band");
  Expect(worstOnBand <= 4, "... and within 4 levels on it");
  Expect(planet_test::MaxDifference(shadowsPacked, noShadows, 8) > 8,
         "the shadows show (the picture differs from the one without them)");
  // A second light reads the night alpha at its own offsets (no shared read):
  // still within 1 level of the mask's shadows off light 0's terminator band.
  vtkNew<vtkLight> second;
  second->DeepCopy(earth.Sun);
  double d[3];
  planet_test::GeoDirection(-10, 30, d, earth.Rotation);
  second->SetPosition(26 * d[0], 26 * d[1], 26 * d[2]);
  second->SetIntensity(0.5);
  earth.Renderer->AddLight(second);
  auto twoUnpacked = earth.Draw(false);
  auto twoPacked = earth.Draw(true);
  const std::string twoKey = earth.Mapper->GetLayerKey();
  earth.Renderer->RemoveLight(second);
  const int twoWorst = planet_test::MaxDifference(twoPacked, twoUnpacked, 1, nullptr, &offBand);
  std::cout << "  two lights: " << twoKey << ": largest difference " << twoWorst
            << " levels off the band\n";
  Expect(Has(twoKey, "x2|cloud shadows(night alpha)") && twoWorst <= 1 &&
           planet_test::MaxDifference(twoPacked, shadowsPacked, 8) > 8,
         "two lights: the second's shadow from the night alpha as from the mask, within 1 level");
  int cityLights = 0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      const bool unlit =
        planet_test::PixelSide(earth.Renderer, earth.Sun->GetPosition(), x, y) == 1;
      cityLights +=
        unlit && !band[y * size[0] + x] && planet_test::Pixel(shadowsPacked, x, y)[0] > 40;
    }
  }
  std::cout << "  " << cityLights << " city-light pixels beyond the terminator\n";
  Expect(cityLights > 20,
         "the city lights show beyond the terminator (the shared read's other half)");
  std::fill(m, m + dims[0] * dims[1], 255); // the mask changed again: the density is remade
  earth.Mask->Modified();
  auto denseUnpacked = earth.Draw(false);
  auto densePacked = earth.Draw(true);
  Expect(planet_test::MaxDifference(densePacked, shadowsPacked, 8) > 8 &&
           planet_test::MaxDifference(densePacked, denseUnpacked, 1, nullptr, &offBand) <= 1,
         "a changed mask remakes the shadows' density (as unpacked draws it)");
  // A night texture sampled unlike the clouds cannot take their density: the
  // shadows read a one-channel map of their own, within 1 level everywhere.
  vtkTexture* nightTexture =
    earth.Actor->GetProperty()->GetTexture(vtkPlanetMapper::GetTextureName(vtkPlanetMapper::NIGHT));
  nightTexture->SetInterpolate(!nightTexture->GetInterpolate());
  auto mapUnpacked = earth.Draw(false);
  auto mapPacked = earth.Draw(true);
  const std::string mapKey = earth.Mapper->GetLayerKey();
  const int mapWorst = planet_test::MaxDifference(mapPacked, mapUnpacked, 1);
  std::cout << "  " << mapKey << ": largest difference " << mapWorst << " levels\n";
  Expect(Has(mapKey, "cloud shadows(map)"),
         "a night texture sampled unlike the clouds: the density in a map of its own");
  Expect(mapWorst <= 1, "shadows from the density map = shadows from the mask, within 1 level");
  nightTexture->SetInterpolate(!nightTexture->GetInterpolate());
  nightTexture->SetWrap(vtkTexture::MirroredRepeat); // a wrap mode of its own: the same
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "cloud shadows(map)"),
         "a night texture wrapped unlike the clouds: the density in a map of its own");
  nightTexture->SetWrap(vtkTexture::Repeat);
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "cloud shadows(night alpha)"),
         "sampled alike again: the density back in the night alpha");
  // A border colour of its own matters only where it is sampled.
  nightTexture->SetBorderColor(1.0f, 0.0f, 0.0f, 1.0f);
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "cloud shadows(night alpha)"),
         "a border colour of its own, wrapped with Repeat: the density still in the night alpha");
  nightTexture->SetWrap(vtkTexture::ClampToBorder);
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "cloud shadows(map)"),
         "a border colour of its own, clamped to the border: the density in a map of its own");
  nightTexture->SetWrap(vtkTexture::Repeat);
  nightTexture->SetBorderColor(0.0f, 0.0f, 0.0f, 0.0f);
  earth.Mapper->SetCloudShadowStrength(0.0);
  earth.SunFrom(-30, 0);

  // 5. What cannot be packed without loss stays separate.
  auto smallMask =
    planet_test::MakeImage(512, 256, 1, [](double, double, unsigned char* p) { p[0] = 200; });
  earth.SetLayer(vtkPlanetMapper::CLOUD_MASK, smallMask);
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "clouds(mask)"), "a mask of another size: separate");
  auto wide = vtkSmartPointer<vtkImageData>::New();
  wide->SetDimensions(dims[0], dims[1], 1);
  wide->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* w = static_cast<unsigned short*>(wide->GetScalarPointer());
  std::fill(w, w + dims[0] * dims[1], 40000);
  earth.SetLayer(vtkPlanetMapper::CLOUD_MASK, wide);
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "clouds(mask)"), "a 16-bit mask: separate");
  auto dayWithAlpha = planet_test::MakeImage(dims[0], dims[1], 4,
                                             [](double, double, unsigned char* p)
                                             {
                                               p[0] = p[1] = p[2] = 128;
                                               p[3] = 255;
                                             });
  earth.SetLayer(vtkPlanetMapper::DAY, dayWithAlpha);
  earth.Draw(true);
  Expect(Has(earth.Mapper->GetLayerKey(), "glint(mask)"),
         "a day image with its own alpha: the water mask stays separate");
  return planet_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The composer puts exactly the code of the layers a scene has into the
// shaders: for every layer subset and light setup, identifiers of absent
// layers do not appear, those of present layers do, the normal-map shader
// declares its tangent attribute, and every placeholder is resolved.
#include "vtkPlanetShaderComposer.h"

#include "vtkNew.h"

#include <iostream>
#include <set>
#include <string>

namespace
{
int failures = 0;

bool Has(const std::string& code, const char* what)
{
  return code.find(what) != std::string::npos;
}

int Count(const std::string& code, const char* what)
{
  int n = 0;
  for (auto at = code.find(what); at != std::string::npos; at = code.find(what, at + 1))
  {
    ++n;
  }
  return n;
}

void Expect(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}
} // namespace

int TestPlanetShaderComposer(int, char*[])
{
  std::set<std::string> keys;
  for (int mask = 0; mask < 32; ++mask)
  {
    for (int complexity = 0; complexity <= 3; ++complexity)
    {
      const int lights = complexity == 0 ? 0 : (complexity == 1 ? 1 : 2);
      for (int handed = 0; handed < 2; ++handed)
      {
        vtkNew<vtkPlanetShaderComposer> c;
        const bool day = mask & 1, night = mask & 2, clouds = mask & 4, cloudMask = mask & 8,
                   normal = mask & 16;
        c->SetDayLayer(day);
        c->SetNightLayer(night);
        c->SetCloudLayer(clouds);
        c->SetCloudMaskLayer(cloudMask);
        c->SetNormalMapLayer(normal);
        c->SetTangentsWithHandedness(handed != 0);
        c->SetLightComplexity(complexity);
        c->SetNumberOfLights(lights);
        const std::string vs = c->GetVertexDeclarations() + c->GetVertexImplementation();
        const std::string fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
        const std::string all = vs + fs;
        const std::string what = "layers " + c->GetKey();
        const bool relief = normal && complexity > 0;

        Expect(Has(fs, "texture(planetDay") == day, what + ": day sampling iff day layer");
        Expect(Has(all, "planetNight") == night, what + ": night code iff night layer");
        Expect(Has(all, "planetCloud") == clouds, what + ": cloud code iff cloud layer");
        Expect(Has(all, "planetCloudMask") == (clouds && cloudMask),
               what + ": mask sampling iff mask and clouds");
        Expect(Has(all, "planetNormal") == relief && Has(all, "Tangent") == relief &&
                 Has(all, "TS") == relief,
               what + ": normal-map and tangent code iff normal map (and lighting)");
        Expect(vs.empty() == !relief, what + ": vertex code only for the normal map");
        if (relief)
        {
          Expect(Has(vs, handed ? "in vec4 planetTangentMC;" : "in vec3 planetTangentMC;"),
                 what + ": declares the tangent attribute");
          Expect(Has(vs, "in vec3 planetBinormalMC;") == !handed,
                 what + ": binormal attribute only without handedness");
        }
        Expect(Has(fs, "fragOutput0 = vec4(planetLinearToSRGB(planetColor), opacity);"),
               what + ": encodes the linear result once");
        Expect(!Has(all, "@N@") && !Has(all, "//@section"), what + ": placeholders resolved");
        Expect(!Has(all, "planetSRGBToLinear"), what + ": no sRGB decoding (the GPU decodes)");
        Expect(!Has(all, "planetLunarLambert"), what + ": Lambert has no photometry code");
        Expect(!Has(all, "planetAtm"), what + ": no atmosphere code without the atmosphere");
        // per-light code for every light, none for a missing one
        for (int i = 0; i < 3; ++i)
        {
          const std::string name = "planetLightColor" + std::to_string(i);
          Expect(Has(fs, name.c_str()) == (i < lights),
                 what + ": code for light " + std::to_string(i));
        }
        Expect(Has(fs, "lightPositional") == (complexity == 3),
               what + ": positional code only for positional lights");
        keys.insert(c->GetKey());
      }
    }
  }
  // Distinct code, distinct keys: day x night x {no clouds, mask, luminance}
  // = 12 sets, times {none, T3+B, T4} normal maps for each of the 3 lit setups,
  // and without the normal map unlit (it needs light): 12 * 3 * 3 + 12 = 120.
  std::cout << keys.size() << " distinct keys\n";
  Expect(keys.size() == 120, "keys tell the layer sets apart");

  // Colour layers from images that are not 8-bit: the shader decodes exactly
  // the flagged layers, and a flag on an absent layer adds nothing.
  struct Decode
  {
    const char* Name;
    void (vtkPlanetShaderComposer::*Set)(bool);
    void (vtkPlanetShaderComposer::*SetLayer)(bool);
    const char* Call;
  };
  const Decode decodes[] = {
    { "day", &vtkPlanetShaderComposer::SetDecodeDayInShader, &vtkPlanetShaderComposer::SetDayLayer,
      "planetAlbedo = planetSRGBToLinear(planetAlbedo)" },
    { "night", &vtkPlanetShaderComposer::SetDecodeNightInShader,
      &vtkPlanetShaderComposer::SetNightLayer,
      "planetNightLights = planetSRGBToLinear(planetNightLights)" },
    { "clouds", &vtkPlanetShaderComposer::SetDecodeCloudsInShader,
      &vtkPlanetShaderComposer::SetCloudLayer,
      "planetCloud.rgb = planetSRGBToLinear(planetCloud.rgb)" },
  };
  for (const Decode& d : decodes)
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->SetDayLayer(true);
    c->SetNightLayer(true);
    c->SetCloudLayer(true);
    const std::string plainKey = c->GetKey();
    (c->*d.Set)(true);
    std::string fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    int calls = 0;
    for (const Decode& e : decodes)
    {
      calls += Has(fs, e.Call);
    }
    Expect(Has(fs, "vec3 planetSRGBToLinear(vec3 c)") && Has(fs, d.Call) && calls == 1,
           std::string("decoding ") + d.Name + ": the function and its one call");
    Expect(c->GetKey() != plainKey, std::string("decoding ") + d.Name + ": a key of its own");
    (c->*d.SetLayer)(false);
    fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(!Has(fs, "planetSRGBToLinear"),
           std::string("decoding an absent ") + d.Name + " layer: no code");
  }

  // Photometry: the chosen model's code for every light, its own key; none
  // when unlit (nothing to scatter).
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->DayLayerOn();
    c->SetLightComplexity(2);
    c->SetNumberOfLights(2);
    const std::string lambertKey = c->GetKey();
    const std::string lambertCode = c->GetFragmentImplementation();
    c->SetPhotometry(vtkPlanetShaderComposer::LUNAR_LAMBERT);
    std::string fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(Has(fs, "float planetLunarLambert(") && Count(fs, "planetMcEwenL(dot(planetL") == 2 &&
             !Has(fs, "planetBlinnPhong(planetN"),
           "Lunar-Lambert: its function, McEwen's L for each of 2 lights, no Lambert call");
    Expect(c->GetKey() == lambertKey + "|lunar-lambert", "Lunar-Lambert: a key of its own");
    c->SetPhotometry(vtkPlanetShaderComposer::LOMMEL_SEELIGER);
    fs = c->GetFragmentImplementation();
    Expect(Count(fs, "planetLunarLambertShade(") == 2 && !Has(fs, "planetMcEwenL"),
           "Lommel-Seeliger: L = 1, no phase function");
    c->SetLightComplexity(0);
    Expect(!Has(c->GetFragmentDeclarations() + c->GetFragmentImplementation(), "LunarLambert") &&
             c->GetKey().find("lommel") == std::string::npos,
           "unlit: no photometry code");
    c->SetLightComplexity(2);
    c->SetPhotometry(vtkPlanetShaderComposer::LAMBERT);
    Expect(c->GetFragmentImplementation() == lambertCode && c->GetKey() == lambertKey,
           "back to Lambert: the same code and key");
  }

  // Cloud shadows: one shadowed and restored light colour per light, each
  // light's offset computed in the vertex shader (with the lights' directions
  // there) and read per fragment; nothing without clouds or light.
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->DayLayerOn();
    c->CloudLayerOn();
    c->CloudMaskLayerOn();
    c->SetLightComplexity(3);
    c->SetNumberOfLights(2);
    const std::string plainVS = c->GetVertexDeclarations();
    c->CloudShadowsOn();
    const std::string fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    const std::string vs = c->GetVertexDeclarations() + c->GetVertexImplementation();
    Expect(Count(fs, "planetTexCoord + planetShadowOffset") == 2 &&
             Count(fs, "in vec2 planetShadowOffset") == 2 && Count(fs, "= planetUnshadowed") == 2 &&
             Has(fs, "texture(mask, uv).r") && !Has(fs, "atan(") &&
             Count(vs, "planetShadowOffset1 = planetCloudShadowOffset") == 1 &&
             Count(vs, "vec3 planetLightVC0 =") == 1 &&
             Count(vs, "out vec2 planetShadowOffset") == 2 && !Has(vs, "planetPositionMC") &&
             plainVS.empty(),
           "cloud shadows: per light, offsets from the vertex shader, from the mask");
    Expect(Has(c->GetKey(), "|cloud shadows"), "cloud shadows: a key of their own");
    c->ShadowDensityMapOn(); // the mapper's one-channel density texture
    const std::string mapFS = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(Count(mapFS, "planetShadowDensity(\n    planetShadowMap,") == 2 &&
             Has(mapFS, "texture(map, uv).r") && !Has(mapFS, "planetCloudMask, planetTexCoord +") &&
             Has(c->GetKey(), "|cloud shadows(map)"),
           "cloud shadows from the density map: its own sampler, its own key");
    c->ShadowDensityMapOff();
    c->NightLayerOn();
    const std::string nightAlone = c->GetFragmentImplementation();
    c->ShadowDensityInNightAlphaOn(); // the mapper packed the density into the night's alpha
    const std::string nightFS = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(Count(nightFS, "texture(planetNight, planetTexCoord +") == 2 &&
             Has(nightFS, "planetLightVC0) > 0.0 ? planetShadowOffset0 : vec2(0.0)") &&
             Has(nightFS, "planetNightLights = planetNightTexel.rgb;") &&
             !Has(nightFS, "texture(planetNight, planetTexCoord).rgb") &&
             !Has(nightFS, "planetShadowDensity(") &&
             Has(c->GetKey(), "|cloud shadows(night alpha)"),
           "cloud shadows from the night alpha: light 0's in the city lights' read, light 1's "
           "of its own, a key of their own");
    c->NormalMapLayerOn(); // light 0 could light the far side of the terminator: no sharing
    const std::string bumpyFS = c->GetFragmentImplementation();
    Expect(!Has(bumpyFS, "planetNightTexel") && Count(bumpyFS, "planetShadowDensity(") == 2 &&
             Has(bumpyFS, "texture(planetNight, planetTexCoord).rgb"),
           "cloud shadows from the night alpha with a normal map: each light reads its own");
    c->NormalMapLayerOff();
    c->CloudShadowsOff();
    const std::string unshadowed = c->GetFragmentImplementation();
    c->ShadowDensityInNightAlphaOff();
    Expect(unshadowed == c->GetFragmentImplementation() &&
             Has(unshadowed, "texture(planetNight, planetTexCoord).rgb"),
           "no cloud shadows: the night read as without the flag");
    c->CloudShadowsOn();
    Expect(c->GetFragmentImplementation() == nightAlone, "the flag off: the code as before");
    c->NightLayerOff();
    c->NormalMapLayerOn(); // the normal map needs the vertex lights too: declared once
    const std::string both = c->GetVertexDeclarations() + c->GetVertexImplementation();
    Expect(Count(both, "uniform vec3 lightDirectionVC0;") == 1 &&
             Count(both, "vec3 planetLightVC1 =") == 1 && Has(both, "planetTangentMC") &&
             Count(both, "planetShadowOffset0 = ") == 1,
           "cloud shadows with a normal map: the vertex lights once, for both");
    c->NormalMapLayerOff();
    c->CloudMaskLayerOff();
    Expect(Has(c->GetFragmentImplementation(), "planetShadowDensity(\n    planetClouds") &&
             Has(c->GetFragmentDeclarations(), "planetLinearToSRGB(texture(clouds, uv).rgb)"),
           "cloud shadows without a mask: the luminance of the cloud texture");
    c->CloudLayerOff();
    Expect(!Has(c->GetFragmentDeclarations() + c->GetFragmentImplementation() +
                  c->GetVertexDeclarations(),
                "planetCloudShadow"),
           "cloud shadows without clouds: no code");
  }

  // The day colour and the city lights in one array texture: one read, the
  // layer by the side of the horizon; not with a normal map, undecoded
  // layers or the cloud shadows' density in the night read; off: as before.
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->DayLayerOn();
    c->NightLayerOn();
    c->CloudLayerOn();
    c->SetLightComplexity(2);
    c->SetNumberOfLights(2);
    const std::string separate = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    c->DayNightInOneReadOn();
    const std::string together = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(Count(together,
                 "texture(planetDayNight, vec3(planetTexCoord, planetSunFacing > 0.0 "
                 "? 0.0 : 1.0))") == 1 &&
             Has(together, "uniform sampler2DArray planetDayNight;") &&
             !Has(together, "planetDay,") && !Has(together, "texture(planetNight") &&
             Has(together, "planetNightLights = planetDayNightTexel.rgb;") &&
             Has(c->GetKey(), "night(day's read)"),
           "day and night in one read: one array texture, no 2D reads of either");
    Expect(together.find("planetSunFacing = max(planetSunFacing, dot(planetNg, planetLightVC1))") <
             together.find("texture(planetDayNight"),
           "the layer is chosen after every light's elevation is known");
    c->GlintFromDayAlphaOn();
    Expect(Has(c->GetFragmentImplementation(), "float planetWater = planetDayNightTexel.a;"),
           "the glint's water mask from the day layer's alpha");
    c->GlintFromDayAlphaOff();
    c->NormalMapLayerOn();
    Expect(!Has(c->GetFragmentImplementation(), "planetDayNight") &&
             !Has(c->GetKey(), "day's read"),
           "with a normal map (the unlit side can be lit): two reads");
    c->NormalMapLayerOff();
    c->DecodeNightInShaderOn();
    Expect(!Has(c->GetFragmentImplementation(), "planetDayNight"),
           "a layer the shader decodes: two reads");
    c->DecodeNightInShaderOff();
    c->CloudShadowsOn();
    c->ShadowDensityInNightAlphaOn();
    Expect(!Has(c->GetFragmentImplementation(), "planetDayNight"),
           "the cloud shadows' density in the night read: that read stays the night's");
    c->ShadowDensityInNightAlphaOff();
    c->ShadowDensityMapOn();
    Expect(Has(c->GetFragmentImplementation(), "texture(planetDayNight"),
           "the cloud shadows from a map of their own: day and night still in one read");
    c->CloudShadowsOff();
    c->ShadowDensityMapOff();
    c->DayNightInOneReadOff();
    Expect(c->GetFragmentDeclarations() + c->GetFragmentImplementation() == separate,
           "the flag off: the code as before");
    c->NightLayerOff();
    c->DayNightInOneReadOn();
    Expect(!Has(c->GetFragmentImplementation(), "planetDayNight"),
           "no night layer: nothing to share");
  }

  // Spherical texture coordinates: from the model-space position, and the
  // normal map on the sphere's own frame, with no tangent attributes.
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->DayLayerOn();
    c->NormalMapLayerOn();
    c->SetLightComplexity(2);
    c->SetNumberOfLights(1);
    const std::string meshFS = c->GetFragmentImplementation();
    Expect(Has(meshFS, "vec2 planetTexCoord = tcoordVCVSOutput;") && !Has(meshFS, "planetDirMC"),
           "mesh texture coordinates by default");
    c->SphericalTextureCoordinatesOn();
    const std::string vs = c->GetVertexDeclarations() + c->GetVertexImplementation();
    const std::string fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(Has(vs, "planetPositionMC = planetVertexModel();") && !Has(vs, "planetTangentMC") &&
             !Has(fs, "tcoordVCVSOutput") && Has(fs, "uniform mat3 planetModelToView;") &&
             Has(c->GetKey(), "normalmap(sphere)") && Has(c->GetKey(), "|spherical uv"),
           "spherical coordinates: position in, no tangents, no mesh uv, the sphere's frame");
    c->DayLayerOff();
    c->NormalMapLayerOff();
    Expect(c->GetVertexDeclarations().empty() && !Has(c->GetKey(), "spherical"),
           "spherical coordinates without layers: no code");
  }

  // Atmosphere: its model, the sun (light 0 only) through the air, the
  // surface through it before the one sRGB encode; nothing unlit. The sky
  // shell's code composes from the same model.
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->DayLayerOn();
    c->NightLayerOn();
    c->SetLightComplexity(2);
    c->SetNumberOfLights(2);
    const std::string plainKey = c->GetKey();
    c->AtmosphereOn();
    const std::string fs = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    const std::size_t composite = fs.find("planetColor = planetAtmDisplay(");
    Expect(Has(fs, "vec3 planetAtmScatter(") &&
             Count(fs, "planetLightColor0 *= planetAtmSunTransmittance(") == 1 &&
             !Has(fs, "planetLightColor1 *= planetAtmSunTransmittance(") &&
             composite != std::string::npos && composite > fs.find("planetNightGain *") &&
             composite < fs.find("fragOutput0 = vec4(planetLinearToSRGB(planetColor)"),
           "atmosphere: the model, light 0 through the air, the surface through it after the "
           "night lights and before the output");
    Expect(Has(c->GetVertexImplementation(), "planetPositionMC = planetVertexModel();"),
           "atmosphere: the model-space position");
    Expect(c->GetKey() == plainKey + "|atmosphere", "atmosphere: a key of its own");
    c->SetLightComplexity(0);
    Expect(!Has(c->GetFragmentDeclarations() + c->GetFragmentImplementation(), "planetAtm") &&
             c->GetVertexImplementation().empty(),
           "atmosphere unlit: no code (no sun)");
    const std::string sky = vtkPlanetShaderComposer::GetSkyFragmentDeclarations() +
      vtkPlanetShaderComposer::GetSkyFragmentImplementation();
    Expect(Has(sky, "vec3 planetAtmScatter(") && Has(sky, "if (gl_FrontFacing)") &&
             Has(sky, "fragOutput0 = ") && !Has(sky, "//@section") &&
             Has(vtkPlanetShaderComposer::GetSkyVertexImplementation(), "planetPositionMC"),
           "sky shell: the same model, back faces, its own output");
  }

  // The data layer: no code without it; with it, the data colour taken out
  // of VTK's material colours before anything reads them, and blended where
  // the mode says.
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->SetDayLayer(true);
    c->SetCloudLayer(true);
    c->SetLightComplexity(2);
    c->SetNumberOfLights(1);
    const std::string plain = c->GetFragmentDeclarations() + c->GetFragmentImplementation();
    Expect(!Has(plain, "planetData"), "no data layer: no data code");
    c->SetDataLayer(vtkPlanetShaderComposer::DATA_BELOW_CLOUDS);
    std::string impl = c->GetFragmentImplementation();
    Expect(Has(c->GetFragmentDeclarations(), "uniform float planetDataOpacity;") &&
             Has(c->GetFragmentDeclarations(), "vec3 planetSRGBToLinear("),
           "data layer: its opacity and the sRGB decoding declared");
    Expect(
      impl.find("vec3 planetDataColor") < impl.find("diffuseColor * planetDiffuseLight") &&
        impl.find("planetAlbedo = mix(planetAlbedo, planetDataColor") <
          impl.find("vec3 planetColor = planetAlbedo") &&
        impl.find("vec3 planetColor = planetAlbedo") < impl.find("planetCloudDensity"),
      "data below the clouds: taken first, blended into the albedo before the surface and clouds");
    Expect(Has(c->GetKey(), "data(below clouds)"), "data below the clouds: in the key");
    c->SetDataLayer(vtkPlanetShaderComposer::DATA_ABOVE_CLOUDS);
    impl = c->GetFragmentImplementation();
    Expect(!Has(impl, "planetAlbedo = mix(planetAlbedo, planetDataColor") &&
             impl.find("planetColor = mix(planetColor,\n    planetDataColor") >
               impl.find("mix(planetColor, planetCloudColor"),
           "data above the clouds: blended after the clouds");
    c->SetDataLayer(vtkPlanetShaderComposer::NO_DATA_LAYER);
    Expect(c->GetFragmentDeclarations() + c->GetFragmentImplementation() == plain,
           "data layer off again: the same code as before");
  }

  // One sun among the lights: only its code (shading, the city lights'
  // terminator, its cloud shadow, the air), its own key; -1 all lights again.
  {
    vtkNew<vtkPlanetShaderComposer> c;
    c->DayLayerOn();
    c->NightLayerOn();
    c->CloudLayerOn();
    c->CloudShadowsOn();
    c->AtmosphereOn();
    c->SetLightComplexity(2);
    c->SetNumberOfLights(3);
    const std::string allKey = c->GetKey();
    const std::string allCode = c->GetFragmentImplementation();
    c->SetOnlyLight(1);
    const std::string fs = c->GetFragmentImplementation();
    Expect(Has(fs, "planetLightColor1 *= planetAtmSunTransmittance") &&
             Has(fs, "dot(planetNg, planetLightVC1)") && !Has(fs, "planetLightColor0") &&
             !Has(fs, "planetLightColor2") && !Has(fs, "planetLightVC0") &&
             Count(fs, "planetBlinnPhong(planetN") == 1,
           "sun light 1 of 3: only light 1's code, the air on it");
    Expect(c->GetKey() != allKey && Has(c->GetKey(), "|sun light 1"),
           "sun light 1: a key of its own");
    c->SetOnlyLight(-1);
    Expect(c->GetFragmentImplementation() == allCode && c->GetKey() == allKey,
           "all lights again: the same code and key");
  }

  // The overlay lines' code: none unless lit or through the air; each part only when asked for.
  {
    using C = vtkPlanetShaderComposer;
    Expect(C::GetOverlayVertexDeclarations(false, false).empty() &&
             C::GetOverlayVertexImplementation(false, false).empty() &&
             C::GetOverlayFragmentDeclarations(false, false).empty() &&
             C::GetOverlayFragmentImplementation(false, false).empty(),
           "overlay neither lit nor through the air: no code (VTK's own lines)");
    for (bool lit : { false, true })
    {
      for (bool air : { false, true })
      {
        if (!lit && !air)
        {
          continue;
        }
        const std::string what = std::string("overlay") + (lit ? " lit" : "") + (air ? " air" : "");
        const std::string fs =
          C::GetOverlayFragmentDeclarations(lit, air) + C::GetOverlayFragmentImplementation(lit, air);
        const std::string vs =
          C::GetOverlayVertexDeclarations(lit, air) + C::GetOverlayVertexImplementation(lit, air);
        Expect(Has(vs, "planetPositionMC = planetVertexModel();") && Has(fs, "in vec3 planetPositionMC;"),
               what + ": the model position");
        Expect(Has(fs, "planetOverlaySunMC") == lit, what + ": the sun's uniforms iff lit");
        Expect(Has(fs, "planetAtmScatter(") == air, what + ": the air's code iff through the air");
        Expect(Has(fs, "planetAtmSunTransmittance(planetOverlayNormal)") == (lit && air),
               what + ": the sun through the air iff both");
        Expect(Count(fs, "fragOutput0 =") == 1 && !Has(fs, "//@section"),
               what + ": one output, sections resolved");
      }
    }
  }

  // Section(): extraction and light index substitution.
  const char* snippet = "//@section A\nx@N@ = 1;\n//@section B\ny = 2;\n";
  Expect(vtkPlanetShaderComposer::Section(snippet, "A", 3) == "x3 = 1;\n", "Section A, light 3");
  Expect(vtkPlanetShaderComposer::Section(snippet, "B") == "y = 2;\n", "Section B");
  Expect(vtkPlanetShaderComposer::Section(snippet, "C").empty(), "missing section is empty");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

//@section FSExtensions
#extension GL_ARB_shader_image_load_store : require
//@section FSDec
// Tiled layers (vtkPlanetMapper::SetLayerTiles): virtual texturing. Each
// tiled layer has a cache texture of slots of TileSize + 2 texels (a tile and
// its one-texel border, for filtering across tile edges), a page table (one
// RGBA8 texel per tile of every level, the levels' tables one above the
// other: the tile's slot in .rg, .a = 1 when it is resident) and a request
// image of the same layout, which the fragments stamp with the render's
// number: the mapper reads it back after the render and loads what was asked
// for. A tile that is not resident reads its nearest resident ancestor (the
// levels of two tiles or fewer always are), so there is never a hole.

// Looks up the tile of `uv` (u wrapped, v clamped) at one level (its texels
// in .xy, its first page-table row in .z): true when it is resident, with
// its slot and the position in it in texels.
bool planetTileLookup(sampler2D pages, vec3 level, float tileSize, vec2 uv, out vec2 slot,
  out vec2 local)
{
  vec2 p = vec2(fract(uv.x), clamp(uv.y, 0.0, 1.0)) * level.xy;
  vec2 tile = min(floor(p / tileSize), ceil(level.xy / tileSize) - 1.0);
  vec4 entry = texelFetch(pages, ivec2(tile) + ivec2(0, int(level.z)), 0);
  slot = floor(entry.rg * 255.0 + 0.5);
  local = p - tile * tileSize;
  return entry.a > 0.5;
}

// The page-table texel of the tile of `uv` at one level.
ivec2 planetTilePage(vec3 level, float tileSize, vec2 uv)
{
  vec2 p = vec2(fract(uv.x), clamp(uv.y, 0.0, 1.0)) * level.xy;
  return ivec2(min(floor(p / tileSize), ceil(level.xy / tileSize) - 1.0)) + ivec2(0, int(level.z));
}
//@section FSDecLayer
// Tiled layer @T@.
uniform sampler2D @T@Cache;
uniform sampler2D @T@Pages;
layout(r32ui) writeonly uniform uimage2D @T@Requests;
uniform vec3 @T@Levels[24]; // each level's texels (x, y) and first page-table row
uniform int @T@LevelCount;
uniform int @T@Stamp;
uniform float @T@TileSize;
uniform vec2 @T@CacheTexels;
uniform float @T@UOffset; // the map's u at the layers' u = 0 (its west edge turned to 180 W)
uniform int @T@Nearest;   // 1: each texel a square of its colour (vtkPlanetTileProvider::Interpolate off)

// The texel at uv from level `first`, or from its nearest resident ancestor.
vec4 @T@Level(vec2 uv, int first)
{
  for (int k = first; k < @T@LevelCount; ++k)
  {
    vec2 slot, local;
    if (planetTileLookup(@T@Pages, @T@Levels[k], @T@TileSize, uv, slot, local) ||
      k == @T@LevelCount - 1)
    {
      vec2 texel = slot * (@T@TileSize + 2.0) + 1.0 + local;
      return @T@Nearest != 0 ? texelFetch(@T@Cache, ivec2(texel), 0)
                             : textureLod(@T@Cache, texel / @T@CacheTexels, 0.0);
    }
  }
  return vec4(0.0);
}

// The layer at uv: the level from uv's screen derivatives (in level-0
// texels, as OpenGL chooses a mip level), trilinear between two levels. One
// pixel of each 2x2 block of front faces asks for the tiles it would show: a
// tile spans far more than two pixels at the level it is asked for.
vec4 @T@Texture(vec2 uv)
{
  uv.x += @T@UOffset;
  vec2 dx = dFdx(uv) * @T@Levels[0].xy;
  vec2 dy = dFdy(uv) * @T@Levels[0].xy;
  float lod = clamp(0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-20)), 0.0,
    float(@T@LevelCount - 1));
  int fine = @T@Nearest != 0 ? int(floor(lod + 0.5)) : int(floor(lod));
  int coarse = @T@Nearest != 0 ? fine : min(fine + 1, @T@LevelCount - 1);
  if (gl_FrontFacing && ((int(gl_FragCoord.x) | int(gl_FragCoord.y)) & 1) == 0)
  {
    uvec4 stamp = uvec4(uint(@T@Stamp));
    imageStore(@T@Requests, planetTilePage(@T@Levels[fine], @T@TileSize, uv), stamp);
    imageStore(@T@Requests, planetTilePage(@T@Levels[coarse], @T@TileSize, uv), stamp);
  }
  vec4 texel = @T@Level(uv, fine);
  return coarse == fine ? texel : mix(texel, @T@Level(uv, coarse), lod - float(fine));
}

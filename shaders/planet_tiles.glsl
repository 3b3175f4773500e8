//@section FSExtensions
#extension GL_ARB_shader_image_load_store : require
//@section FSDec
// Tiled layers (vtkPlanetMapper::SetLayerTiles): virtual texturing. Each
// tiled layer has a cache texture of slots of TileSize + 4 texels (a tile and
// its two-texel border, for filtering across tile edges) with a second mip
// level (each slot at half size: the next coarser level's texels, so that
// one trilinear read blends the two levels), a page table (one
// RGBA8 texel per tile of every level, the levels' tables one above the
// other: the tile's slot in .rg, .a = 1 when it is resident) and a request
// image of the same layout, which the fragments stamp with the render's
// number: the mapper reads it back after the render and loads what was asked
// for. A tile that is not resident reads its nearest resident ancestor (the
// levels of two tiles or fewer always are), so there is never a hole.

// The page-table texel of the tile of `uv` (u wrapped, v clamped) at one
// level: its texels in .xy, its first page-table row in .z.
ivec2 planetTilePage(vec3 level, float tileSize, vec2 uv)
{
  vec2 tile = min(floor(uv * level.xy / tileSize), ceil(level.xy / tileSize) - 1.0);
  return ivec2(tile) + ivec2(0, int(level.z));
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

// The layer at uv (wrapped) from level `first`, or from its nearest
// resident ancestor; `page` is uv's page-table texel at `first`. `lod` picks
// the blend of the tile's level and its half-size copy (the next level).
vec4 @T@Level(vec2 uv, int first, ivec2 page, float lod)
{
  vec4 entry = texelFetch(@T@Pages, page, 0);
  int level = first;
  // Not resident: the coarser levels, up to the last, which always is.
  for (int k = first + 1; entry.a < 0.5 && k < @T@LevelCount; ++k)
  {
    level = k;
    page = planetTilePage(@T@Levels[k], @T@TileSize, uv);
    entry = texelFetch(@T@Pages, page, 0);
  }
  vec3 info = @T@Levels[level];
  vec2 tile = vec2(page - ivec2(0, int(info.z)));
  vec2 texel = floor(entry.rg * 255.0 + 0.5) * (@T@TileSize + 4.0) + 2.0 +
    (uv * info.xy - tile * @T@TileSize);
  return @T@Nearest != 0 ? texelFetch(@T@Cache, ivec2(texel), 0)
                         : textureLod(@T@Cache, texel / @T@CacheTexels,
                             clamp(lod - float(level), 0.0, 1.0));
}

// The layer at uv: the level from uv's screen derivatives (in level-0
// texels, as OpenGL chooses a mip level), trilinear between it and the next
// (one read: the slot's two mip levels). One pixel of each 2x2 block of
// front faces asks for its tile: a tile spans far more than two pixels at
// the level it is asked for.
vec4 @T@Texture(vec2 uv)
{
  uv.x += @T@UOffset;
  vec2 dx = dFdx(uv) * @T@Levels[0].xy;
  vec2 dy = dFdy(uv) * @T@Levels[0].xy;
  float lod = clamp(0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-20)), 0.0,
    float(@T@LevelCount - 1));
  uv = vec2(fract(uv.x), clamp(uv.y, 0.0, 1.0));
  int level = @T@Nearest != 0 ? int(floor(lod + 0.5)) : int(floor(lod));
  ivec2 page = planetTilePage(@T@Levels[level], @T@TileSize, uv);
  if (gl_FrontFacing && ((int(gl_FragCoord.x) | int(gl_FragCoord.y)) & 1) == 0)
  {
    imageStore(@T@Requests, page, uvec4(uint(@T@Stamp)));
  }
  return @T@Level(uv, level, page, lod);
}

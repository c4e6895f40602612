#pragma once
/// The order in which a ray loop visits an image: square tiles of kTile x kTile pixels (the
/// unit of parallel work), a tile's pixels row by row. A pixel's upper neighbour ran 16 rays
/// before it, so what it read (voxels, normal codes, shading rows) is still in the core's L2;
/// in image rows it ran a whole row (548 rays in the context view) before. (Z order inside
/// the tile gave no fewer simulated misses: callgrind, README "Speed goals".)
/// Each pixel depends only on its own ray: the order changes no pixel.

namespace tv {

constexpr int kTile = 16;

/// The pixel rectangle [x0, x1) x [y0, y1) of tile number `tile` (row-major tiles) of a
/// width x height image.
struct TileRect {
  int x0, y0, x1, y1;
};
inline int tileCount(int width, int height) { return ((width + kTile - 1) / kTile) * ((height + kTile - 1) / kTile); }
inline TileRect tileRect(int tile, int width, int height) {
  const int tilesX = (width + kTile - 1) / kTile;
  const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
  return {x0, y0, x0 + kTile < width ? x0 + kTile : width, y0 + kTile < height ? y0 + kTile : height};
}

/// Calls `pixel(x, y)` for every pixel of the tile, row by row.
template <typename Pixel>
inline void forEachTilePixel(const TileRect& t, Pixel&& pixel) {
  for (int y = t.y0; y < t.y1; ++y)
    for (int x = t.x0; x < t.x1; ++x) pixel(x, y);
}

} // namespace tv

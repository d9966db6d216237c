#include "testing/terrain_freiburg.h"

#include <gdal.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "testing/paths.h"

namespace gs::testing {
namespace {

struct RasterFile {
  GDALDatasetH handle = nullptr;
  explicit RasterFile(const std::string& path) {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
    handle = GDALOpen(path.c_str(), GA_ReadOnly);
    if (!handle) throw std::runtime_error("cannot open " + path);
  }
  ~RasterFile() {
    if (handle) GDALClose(handle);
  }
  RasterFile(const RasterFile&) = delete;
  RasterFile& operator=(const RasterFile&) = delete;

  std::vector<uint8_t> band(int index, int col0, int row0, int cols, int rows) const {
    GDALRasterBandH b = GDALGetRasterBand(handle, index);
    if (!b) throw std::runtime_error("missing band " + std::to_string(index));
    std::vector<uint8_t> out(static_cast<size_t>(cols) * rows);
    if (GDALRasterIO(b, GF_Read, col0, row0, cols, rows, out.data(), cols, rows, GDT_Byte, 0, 0) !=
        CE_None)
      throw std::runtime_error("RasterIO failed on band " + std::to_string(index));
    return out;
  }
};

}  // namespace

std::optional<Terrain25D> load_freiburg(int col0, int row0, int cols, int rows) {
  auto dir = freiburg_dir();
  if (dir.empty()) return std::nullopt;
  RasterFile elevation((dir / "elevation.tif").string());
  RasterFile mask((dir / "mask.tif").string());
  const int full_cols = GDALGetRasterXSize(elevation.handle);
  const int full_rows = GDALGetRasterYSize(elevation.handle);
  if (GDALGetRasterXSize(mask.handle) != full_cols || GDALGetRasterYSize(mask.handle) != full_rows)
    throw std::runtime_error("Freiburg mask and elevation differ in size");
  if (cols < 0) cols = full_cols - col0;
  if (rows < 0) rows = full_rows - row0;
  if (col0 < 0 || row0 < 0 || cols <= 0 || rows <= 0 || col0 + cols > full_cols ||
      row0 + rows > full_rows)
    throw std::runtime_error("Freiburg crop outside the map");

  double gt[6] = {0, 0.15, 0, 0, 0, -0.15};
  GDALGetGeoTransform(elevation.handle, gt);
  Terrain25D t;
  t.geo.resolution = gt[1];
  t.geo.origin_x = gt[0] + col0 * gt[1];
  t.geo.origin_y = gt[3] + row0 * gt[5];
  t.shrub_height = 0.5;
  t.height = Grid<float>(cols, rows);
  t.terrain = Grid<Terrain>(cols, rows, Terrain::free);
  auto grey = elevation.band(1, col0, row0, cols, rows);
  auto red = mask.band(1, col0, row0, cols, rows);
  auto green = mask.band(2, col0, row0, cols, rows);
  auto blue = mask.band(3, col0, row0, cols, rows);
  for (size_t i = 0; i < grey.size(); ++i) {
    t.height.data[i] = static_cast<float>(grey[i] * 0.05);
    if (!(red[i] > 100 && green[i] > 100 && blue[i] > 100))
      t.terrain.data[i] = Terrain::wall;
    if (red[i] < 120 && green[i] > 200 && blue[i] < 120) t.terrain.data[i] = Terrain::vegetation;
  }
  return t;
}

Mission freiburg_sensing() {
  Mission m;
  m.flight_height = 6.0;
  m.sensor_range = 4.2;
  m.target_height = 0.2;
  return m;
}

}  // namespace gs::testing

// gs-make-dsm-case CASE SOURCE_MAP_DIR OUTPUT_DIR: turns a map of gs-make-terrain (PNG elevation,
// resolution in map.json) into elevation data as users bring it, a GeoTIFF DSM that carries its
// own cell size, origin and CRS (map.json then gives neither):
//   nodata      Float32 heights in metres in EPSG:32632, the top-right corner clipped to the band's
//               NoData value −FLT_MAX (as DSMs cut to a survey area are); the chain must plan it
//   geographic  the same cells georeferenced in EPSG:4326 (degrees); refused with the fix
//   palette     8-bit colour indices with a colour table instead of heights; refused
// The mission (gs-mission/2, metres) is copied as it is. Test tooling for real_dsm_test.sh.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "core/json_io.h"
#include "core/map_io.h"
#include "core/raster_io.h"
#include "testing/geotiff_writer.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: gs-make-dsm-case nodata|geographic|palette SOURCE_MAP_DIR OUTPUT_DIR\n";
    return 2;
  }
  const std::string kind = argv[1];
  const fs::path source = argv[2], out = argv[3];
  try {
    const gs::MapSpec spec = gs::read_map_spec(source / "map.json");
    if (!spec.resolution) throw gs::Error("the source map must give its resolution");
    const double res = *spec.resolution;
    gs::RasterInfo info;
    const gs::Grid<float> raw = gs::read_height_raster(spec.elevation_path, &info);
    gs::testing::GeoTiffSpec tif;
    tif.cols = raw.cols;
    tif.rows = raw.rows;
    constexpr double kNoData = -3.4028234663852886e38;
    const bool clipped = kind == "nodata" || kind == "geographic";
    // The clipped corner: the triangle above the diagonal of the top-right quarter, away from the start.
    auto outside = [&](int c, int r) { return clipped && (c - raw.cols / 2) > r; };
    for (int r = 0; r < raw.rows; ++r)
      for (int c = 0; c < raw.cols; ++c)
        tif.values.push_back(outside(c, r) ? kNoData : raw.at(c, r) * spec.height_scale + spec.height_offset);
    if (kind == "nodata") {
      tif.geotransform = {412000.0, res, 0, 5320000.0, 0, -res};
      tif.crs = "EPSG:32632";
      tif.has_no_data = true;
      tif.no_data = kNoData;
    } else if (kind == "geographic") {
      const double deg = res / 111320.0;  // about the cell size at the equator, in degrees
      tif.geotransform = {7.835, deg, 0, 48.0125, 0, -deg};
      tif.crs = "EPSG:4326";
      tif.has_no_data = true;
      tif.no_data = kNoData;
    } else if (kind == "palette") {
      tif.float32 = false;
      for (double& v : tif.values) v = std::clamp(std::round(v), 0.0, 255.0);
      tif.geotransform = {412000.0, res, 0, 5320000.0, 0, -res};
      tif.crs = "EPSG:32632";
      for (int i = 0; i < 256; ++i) tif.palette.push_back({short(i), short(255 - i), short(i / 2)});
    } else {
      std::cerr << "gs-make-dsm-case: error: unknown case \"" << kind << "\"\n";
      return 2;
    }
    fs::create_directories(out);
    gs::testing::write_geotiff(out / "elevation.tif", tif);
    if (!spec.mask_path.empty()) fs::copy_file(spec.mask_path, out / "mask.png", fs::copy_options::overwrite_existing);
    fs::copy_file(spec.mission_path, out / "mission.json", fs::copy_options::overwrite_existing);
    // map.json: the source's, with the GeoTIFF's own georeferencing and the heights in metres.
    gs::Json map = gs::read_json_file(source / "map.json");
    map["name"] = map["name"].get<std::string>() + "-dsm-" + kind;
    map["elevation"] = {{"file", "elevation.tif"}};
    map.erase("resolution");
    map.erase("origin");
    map.erase("geographic_origin");
    if (!spec.mask_path.empty()) map["mask"]["file"] = "mask.png";
    std::ofstream(out / "map.json") << map.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "gs-make-dsm-case: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

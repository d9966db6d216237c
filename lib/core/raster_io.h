#pragma once
// Raster files: elevation and class masks in (PNG 8/16-bit through OpenCV, GeoTIFF through GDAL),
// rasters out (GeoTIFF keeping the georeferencing, or PNG), every write atomic.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/limits.h"
#include "core/raster.h"

namespace gs {

// GDAL's drivers registered once, with its own error printing off: errors reach the user once, as
// our gs::Error (for every module that calls GDAL: rasters here, vector layers in export/).
void init_gdal();
// GDAL's last error message (then cleared), or `fallback` when it has none.
std::string gdal_message(const std::string& fallback);

struct RasterInfo {
  int cols = 0, rows = 0, bands = 0;
  bool has_geotransform = false;
  GeoTransform geo;  // resolution/origin valid only when has_geotransform
};

// Rasters above `max_cells` cells are refused before their pixels are allocated.
// Band 1 (a grey image stored as identical RGB bands reads as its first band) as raw values;
// cells without data (NaN, or the band's GDAL NoData value) come back as NaN. Refuses a GeoTIFF
// in a geographic CRS (degrees; the message suggests the UTM zone) and a palette band. The CRS
// goes into info->geo.crs as "EPSG:n", or as one-line WKT when it has no such code.
Grid<float> read_height_raster(const std::string& path, RasterInfo* info,
                               size_t max_cells = kDefaultMaxCells);
// The same file's georeferencing and CRS from its header alone, without reading the cells
// (cols/rows are 0 for a PNG).
RasterInfo read_height_raster_info(const std::string& path, size_t max_cells = kDefaultMaxCells);
// An 8-bit colour image as CV_8UC3 in R, G, B order (alpha dropped); a palette band is expanded
// to the colours of its RGB or grey colour table.
cv::Mat read_rgb_raster(const std::string& path, size_t max_cells = kDefaultMaxCells);

// What a GIS shows of a raster's band: its description, the value that stands for "no data", and
// for a class raster the name and colour of each value (a colour table in the file, and the names
// as band metadata CLASS_<value>, both inside the GeoTIFF: no .aux.xml beside it).
struct RasterClass {
  int value = 0;
  std::string name;
  uint8_t r = 0, g = 0, b = 0;
};
struct RasterStyle {
  std::string description;
  std::optional<double> no_data;
  std::vector<RasterClass> classes;
};

// Single-band 8-bit (16-bit) GeoTIFF with the given georeferencing.
void write_geotiff_u8(const std::string& path, const Grid<uint8_t>& grid, const GeoTransform& geo,
                      const RasterStyle& style = {});
void write_geotiff_u16(const std::string& path, const Grid<uint16_t>& grid, const GeoTransform& geo,
                       const RasterStyle& style = {});
// PNG through OpenCV (BGR or grey Mat), atomically.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace gs

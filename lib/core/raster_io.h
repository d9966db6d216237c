#pragma once
// Raster files: elevation and class masks in (PNG 8/16-bit through OpenCV, GeoTIFF through GDAL),
// rasters out (GeoTIFF keeping the georeferencing, or PNG), every write atomic.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "core/limits.h"
#include "core/raster.h"

namespace gs {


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
// An 8-bit colour image as CV_8UC3 in R, G, B order (alpha dropped); a palette band is expanded
// to the colours of its RGB or grey colour table.
cv::Mat read_rgb_raster(const std::string& path, size_t max_cells = kDefaultMaxCells);

// Single-band 8-bit GeoTIFF with the given georeferencing.
void write_geotiff_u8(const std::string& path, const Grid<uint8_t>& grid, const GeoTransform& geo);
void write_geotiff_u16(const std::string& path, const Grid<uint16_t>& grid, const GeoTransform& geo);
// PNG through OpenCV (BGR or grey Mat), atomically.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace gs

#pragma once
// Small GeoTIFFs written with GDAL's own API, the way real elevation data arrives: a band NoData
// value, a CRS given by EPSG code, by WKT/PROJ text without one, or geographic, a colour palette.
// Tests write them into a temporary folder at run time, so no binary fixture is committed.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace gs::testing {

struct GeoTiffSpec {
  int cols = 0, rows = 0;
  std::vector<double> values;              // row by row, cols × rows
  bool float32 = true;                     // else 8-bit unsigned
  std::array<double, 6> geotransform{};    // GDAL order; all zero: none written
  std::string crs;                         // anything OGRSpatialReference::SetFromUserInput takes; empty: none
  bool has_no_data = false;
  double no_data = 0;
  std::vector<std::array<short, 3>> palette;  // RGB colour table (8-bit bands only); empty: none
};

// Writes the file; throws std::runtime_error when GDAL refuses.
void write_geotiff(const std::filesystem::path& path, const GeoTiffSpec& spec);

// Whether the GeoTIFF's CRS is `crs` (OGRSpatialReference::IsSame); false when it has none.
bool has_same_crs(const std::filesystem::path& path, const std::string& crs);

// The values of band 1, row by row.
std::vector<double> read_values(const std::filesystem::path& path);

}  // namespace gs::testing

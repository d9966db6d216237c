#pragma once
// Checks of gs-export's files that use only GDAL/OGR and JSON parsing, not the export library, so
// that a file is judged as QGIS or QGroundControl would read it. GoogleTest assertions inside.
#include <ogrsf_frmts.h>

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace gs::testing {

// The CRS of a GeoTIFF (axis order x, y), and its geotransform.
struct RasterFrame {
  std::unique_ptr<OGRSpatialReference> crs;
  double gt[6] = {0, 1, 0, 0, 0, -1};
  int cols = 0, rows = 0;
};
RasterFrame raster_frame(const std::filesystem::path& tif);

// Opens the GeoPackage; checks it has exactly `layers` (any order), each with at least one
// feature but "bridges" (a polygon without holes has none), the raster's CRS and only valid
// geometries; and that every feature of "poses" lies in the raster cell its col/row attributes
// name. Returns the number of features checked.
size_t check_geopackage(const std::filesystem::path& gpkg, const RasterFrame& raster,
                        const std::vector<std::string>& layers);

// RFC 7946: a FeatureCollection without "crs", every position [lon, lat(, z)] in range, rings
// closed with exteriors counter-clockwise and holes clockwise; OGR reads it and finds every
// geometry valid. For a poses file, every pose lies in the cell it names once transformed back.
size_t check_geojson(const std::filesystem::path& file, const RasterFrame& raster);

// A mission item decoded from a .plan or a QGC WPL 110 file, back in the raster's CRS.
struct DecodedItem {
  int command = 0;
  int frame = 0;
  double hold = 0;
  Point3 world;  // x, y in the raster's CRS; z = relative altitude + home altitude
};
struct DecodedMission {
  Point3 home;
  std::vector<DecodedItem> items;
};
// Checks the .plan against QGroundControl's plan format (keys, versions, item shape) and decodes it.
DecodedMission read_qgc_plan(const std::filesystem::path& plan, const RasterFrame& raster);
// Checks the tab-separated QGC WPL 110 format (item 0 = home) and decodes it.
DecodedMission read_wpl(const std::filesystem::path& file, const RasterFrame& raster);

}  // namespace gs::testing

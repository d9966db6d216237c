#pragma once
// Where a map lies on the earth, for the exports GIS and ground-control software read: the map's
// own CRS (a GeoTIFF's, or map.json's "crs"), or, for a map without one, the local transverse
// Mercator centred on its geographic origin (map.json "geographic_origin" or --origin; core/crs.h),
// in which world metres are projected metres unchanged. docs/export.md says why.
#include <memory>
#include <optional>
#include <string>

#include "core/geometry.h"
#include "core/mission.h"
#include "core/raster.h"

class OGRSpatialReference;
class OGRCoordinateTransformation;

namespace gs::exporter {

struct LatLon {
  double lat = 0, lon = 0;  // WGS 84 degrees
};

class Georeference {
 public:
  // From the map's CRS (`geo.crs`, "EPSG:n" or WKT) or, when it has none, the geographic origin
  // (`origin`, WGS 84 position of world (0, 0)). Throws gs::Error(where, ...) when the map has
  // neither or GDAL cannot read its CRS; `origin` given for a map with a CRS is refused too.
  Georeference(const GeoTransform& geo, const std::optional<MapSpec::GeographicOrigin>& origin,
               const std::string& where);
  ~Georeference();
  Georeference(const Georeference&) = delete;
  Georeference& operator=(const Georeference&) = delete;

  // The CRS layers are written in: the map's, or the local transverse Mercator.
  const OGRSpatialReference& crs() const { return *crs_; }
  // "EPSG:32617", or "local transverse Mercator at 48.0125 N, 7.835 E".
  const std::string& description() const { return description_; }
  bool local() const { return local_; }

  LatLon to_wgs84(double x, double y) const;
  Point2 from_wgs84(const LatLon& p) const;

 private:
  std::unique_ptr<OGRSpatialReference> crs_, wgs84_;
  std::unique_ptr<OGRCoordinateTransformation> forward_, backward_;
  std::string description_;
  bool local_ = false;
};

// "48.0125,7.835" → the origin; throws gs::UsageError unless it is two finite numbers in range.
MapSpec::GeographicOrigin parse_origin(const std::string& text);

}  // namespace gs::exporter

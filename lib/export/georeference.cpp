#include "export/georeference.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <sstream>

#include "core/crs.h"
#include "core/error.h"
#include "core/number.h"

namespace gs::exporter {

namespace {

// Axis order longitude, latitude (x, y) for every CRS: GDAL 3 would otherwise follow the EPSG
// order (latitude first) for geographic CRSs and some projected ones.
std::unique_ptr<OGRSpatialReference> traditional(std::unique_ptr<OGRSpatialReference> srs) {
  srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

void check_origin(const MapSpec::GeographicOrigin& o, const std::string& where) {
  if (!std::isfinite(o.lat) || o.lat < -90 || o.lat > 90)
    throw Error(where, "geographic origin: latitude " + shortest(o.lat) + " is not between -90 and 90");
  if (!std::isfinite(o.lon) || o.lon < -180 || o.lon > 180)
    throw Error(where, "geographic origin: longitude " + shortest(o.lon) + " is not between -180 and 180");
}

}  // namespace

Georeference::Georeference(const GeoTransform& geo, const std::optional<MapSpec::GeographicOrigin>& origin,
                           const std::string& where)
    : crs_(std::make_unique<OGRSpatialReference>()), wgs84_(std::make_unique<OGRSpatialReference>()) {
  if (!geo.crs.empty()) {
    if (origin)
      throw Error(where, "the map has a CRS (" + geo.crs + "); a geographic origin is only for maps without one");
    if (crs_->SetFromUserInput(geo.crs.c_str()) != OGRERR_NONE)
      throw Error(where, "GDAL cannot read the map's CRS " + geo.crs);
    if (crs_->IsGeographic()) throw Error(where, "the map's CRS " + geo.crs + " is geographic (degrees)");
    description_ = geo.crs.rfind("EPSG:", 0) == 0 ? geo.crs : std::string("the map's WKT CRS");
  } else {
    if (!origin)
      throw Error(where,
                  "the map has no CRS; give its geographic origin with --origin LAT,LON "
                  "(or \"geographic_origin\" in map.json)");
    check_origin(*origin, where);
    if (crs_->SetFromUserInput(local_transverse_mercator(*origin).c_str()) != OGRERR_NONE)
      throw Error(where, "GDAL cannot build the local transverse Mercator CRS");
    local_ = true;
    std::ostringstream d;
    d << "local transverse Mercator at " << shortest(std::fabs(origin->lat)) << (origin->lat < 0 ? " S, " : " N, ")
      << shortest(std::fabs(origin->lon)) << (origin->lon < 0 ? " W" : " E");
    description_ = d.str();
  }
  crs_ = traditional(std::move(crs_));
  wgs84_->SetWellKnownGeogCS("WGS84");
  wgs84_ = traditional(std::move(wgs84_));
  forward_.reset(OGRCreateCoordinateTransformation(crs_.get(), wgs84_.get()));
  backward_.reset(OGRCreateCoordinateTransformation(wgs84_.get(), crs_.get()));
  if (!forward_ || !backward_) throw Error(where, "GDAL cannot transform " + description_ + " to WGS 84");
}

Georeference::~Georeference() = default;

LatLon Georeference::to_wgs84(double x, double y) const {
  double px = x, py = y;
  if (!forward_->Transform(1, &px, &py) || !std::isfinite(px) || !std::isfinite(py))
    throw Error("cannot transform (" + shortest(x) + ", " + shortest(y) + ") from " + description_ + " to WGS 84");
  return {py, px};
}

Point2 Georeference::from_wgs84(const LatLon& p) const {
  double x = p.lon, y = p.lat;
  if (!backward_->Transform(1, &x, &y) || !std::isfinite(x) || !std::isfinite(y))
    throw Error("cannot transform (" + shortest(p.lat) + ", " + shortest(p.lon) + ") from WGS 84 to " + description_);
  return {x, y};
}

MapSpec::GeographicOrigin parse_origin(const std::string& text) {
  const size_t comma = text.find(',');
  auto number = [&](const std::string& s) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v))
      throw UsageError("--origin: expected LAT,LON in degrees, got \"" + text + "\"");
    return v;
  };
  if (comma == std::string::npos) throw UsageError("--origin: expected LAT,LON in degrees, got \"" + text + "\"");
  MapSpec::GeographicOrigin o{number(text.substr(0, comma)), number(text.substr(comma + 1))};
  if (o.lat < -90 || o.lat > 90 || o.lon < -180 || o.lon > 180)
    throw UsageError("--origin: latitude must be within [-90, 90] and longitude within [-180, 180], got \"" + text +
                     "\"");
  return o;
}

}  // namespace gs::exporter

#include "core/crs.h"

#include <ogr_spatialref.h>

#include "core/error.h"

namespace gs {

std::string local_transverse_mercator(const MapSpec::GeographicOrigin& origin) {
  OGRSpatialReference srs;
  srs.SetProjCS("gsearch local transverse Mercator");
  srs.SetWellKnownGeogCS("WGS84");
  // Distortion grows with the square of the distance from the central meridian: 1e-5 at 20 km,
  // far beyond any map gsearch plans over.
  srs.SetTM(origin.lat, origin.lon, 1.0, 0.0, 0.0);
  srs.SetLinearUnits(SRS_UL_METER, 1.0);
  char* wkt = nullptr;
  const char* options[] = {"FORMAT=WKT2_2019", "MULTILINE=NO", nullptr};
  if (srs.exportToWkt(&wkt, options) != OGRERR_NONE || !wkt) {
    CPLFree(wkt);
    throw Error("cannot describe the local transverse Mercator CRS");
  }
  std::string out = wkt;
  CPLFree(wkt);
  return out;
}

GeoTransform output_georeference(const MapSpec& spec, const GeoTransform& geo) {
  GeoTransform out = geo;
  if (out.crs.empty() && spec.geographic_origin) out.crs = local_transverse_mercator(*spec.geographic_origin);
  return out;
}

}  // namespace gs

#pragma once
// The CRS of a map that has none but a geographic origin (map.json "geographic_origin"): a
// transverse Mercator on WGS 84 centred on that origin with scale 1 and no false easting or
// northing, so world metres are its projected metres unchanged. gs-export writes the layers in it
// and the GeoTIFFs carry it, so that they overlay each other and a basemap in a GIS.
#include <string>

#include "core/mission.h"
#include "core/raster.h"

namespace gs {

// WKT (one line) of that CRS.
std::string local_transverse_mercator(const MapSpec::GeographicOrigin& origin);

// The georeferencing an output raster carries: the map's own, with, for a map without a CRS but
// with a geographic origin, the local transverse Mercator as its CRS.
GeoTransform output_georeference(const MapSpec& spec, const GeoTransform& geo);

}  // namespace gs

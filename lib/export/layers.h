#pragma once
// Every stage's output as GIS layers in the map's CRS (export/georeference.h), written through
// GDAL/OGR: one GeoPackage with a layer per kind, or one RFC 7946 GeoJSON file per layer
// (reprojected to WGS 84 by GDAL's GeoJSON driver). docs/export.md lists the layers.
#include <ogrsf_frmts.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/formats.h"
#include "core/formats_io.h"
#include "core/mission.h"
#include "core/raster.h"
#include "export/georeference.h"
#include "export/schedule.h"

namespace gs::exporter {

// A field value; monostate is NULL (e.g. a pose's UAV when no plan was given).
using FieldValue = std::variant<std::monostate, long long, double, std::string>;

struct Field {
  std::string name;
  OGRFieldType type = OFTInteger64;  // OFTInteger64, OFTReal or OFTString
};

struct Feature {
  std::unique_ptr<OGRGeometry> geometry;
  std::vector<FieldValue> values;  // one per field
};

struct Layer {
  std::string name;
  OGRwkbGeometryType type = wkbUnknown;
  std::vector<Field> fields;
  std::vector<Feature> features;
};

// What can be exported: the map and whichever stage outputs were given.
struct ExportInputs {
  const Terrain25D* terrain = nullptr;
  const StageOutputs* stages = nullptr;
  const Schedule* schedule = nullptr;                 // of stages->plan
  const std::vector<UavMission>* missions = nullptr;  // of *schedule, one per UAV
  const Mission* mission = nullptr;  // with a schedule: the sensor of the cleared region (export/cleared.h)
  // File names for messages.
  std::string sweep_name = "sweep.json", poses_name = "poses.json";
};

// Throws gs::Error when the inputs do not belong together (a plan with other steps than the
// poses, a pose naming a line its step does not have, …), naming the file.
std::vector<Layer> build_layers(const ExportInputs& inputs);

// One GeoPackage at `path`, written atomically; same layers give the same bytes (the timestamps
// GeoPackage keeps are pinned, docs/export.md).
void write_geopackage(const std::string& path, const std::vector<Layer>& layers, const Georeference& geo);
// <dir>/<prefix>-<layer>.geojson for every layer, each atomically; returns their paths.
std::vector<std::string> write_geojson(const std::string& dir, const std::string& prefix,
                                       const std::vector<Layer>& layers, const Georeference& geo);

}  // namespace gs::exporter

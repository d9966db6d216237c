#include "testing/export_checks.h"

#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "testing/gdal_dataset.h"
#include "testing/tools.h"

namespace gs::testing {

namespace {

using nlohmann::json;

std::unique_ptr<OGRSpatialReference> wgs84() {
  auto s = std::make_unique<OGRSpatialReference>();
  s->SetWellKnownGeogCS("WGS84");
  s->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

// (lon, lat) → the raster's CRS.
Point2 from_wgs84(const RasterFrame& raster, double lon, double lat) {
  auto geographic = wgs84();
  std::unique_ptr<OGRCoordinateTransformation> t(OGRCreateCoordinateTransformation(geographic.get(), raster.crs.get()));
  EXPECT_TRUE(t);
  double x = lon, y = lat;
  EXPECT_TRUE(t && t->Transform(1, &x, &y));
  return {x, y};
}

// Whether (x, y) lies in cell (col, row) of the raster, its square grown by `slack` metres.
bool in_cell(const RasterFrame& r, double x, double y, long long col, long long row, double slack) {
  const double x0 = r.gt[0] + col * r.gt[1], x1 = x0 + r.gt[1];
  const double y0 = r.gt[3] + row * r.gt[5], y1 = y0 + r.gt[5];  // gt[5] < 0: y1 below y0
  return x >= x0 - slack && x < x1 + slack && y <= y0 + slack && y > y1 - slack;
}

void check_feature_geometry(OGRGeometry* g, const std::string& where) {
  ASSERT_NE(g, nullptr) << where << ": no geometry";
  EXPECT_TRUE(g->IsValid()) << where << ": invalid " << g->getGeometryName();
}

double signed_area(const json& ring) {
  double a = 0;
  for (size_t k = 0; k + 1 < ring.size(); ++k)
    a += ring[k][0].get<double>() * ring[k + 1][1].get<double>() -
         ring[k + 1][0].get<double>() * ring[k][1].get<double>();
  return a / 2;
}

void check_position(const json& p, const std::string& where) {
  ASSERT_TRUE(p.is_array() && (p.size() == 2 || p.size() == 3)) << where;
  EXPECT_GE(p[0].get<double>(), -180) << where;
  EXPECT_LE(p[0].get<double>(), 180) << where;
  EXPECT_GE(p[1].get<double>(), -90) << where;
  EXPECT_LE(p[1].get<double>(), 90) << where;
}

void check_rings(const json& polygon, const std::string& where) {
  for (size_t k = 0; k < polygon.size(); ++k) {
    const json& ring = polygon[k];
    ASSERT_GE(ring.size(), 4u) << where;
    EXPECT_EQ(ring.front(), ring.back()) << where << ": ring not closed";
    for (const json& p : ring) check_position(p, where);
    // RFC 7946 section 3.1.6: exterior counter-clockwise, holes clockwise.
    if (k == 0)
      EXPECT_GT(signed_area(ring), 0) << where << ": exterior ring is clockwise";
    else
      EXPECT_LT(signed_area(ring), 0) << where << ": hole " << k << " is counter-clockwise";
  }
}

void check_geojson_geometry(const json& g, const std::string& where) {
  const std::string type = g.at("type");
  const json& c = g.at("coordinates");
  if (type == "Point")
    check_position(c, where);
  else if (type == "LineString") {
    EXPECT_GE(c.size(), 2u) << where;
    for (const json& p : c) check_position(p, where);
  } else if (type == "Polygon")
    check_rings(c, where);
  else if (type == "MultiPolygon")
    for (const json& poly : c) check_rings(poly, where);
  else
    ADD_FAILURE() << where << ": unexpected geometry type " << type;
}

DecodedItem decode(int command, int frame, const std::vector<double>& params, const RasterFrame& raster,
                   const Point3& home) {
  DecodedItem item;
  item.command = command;
  item.frame = frame;
  item.hold = params[0];
  if (frame == 3) {
    const Point2 p = from_wgs84(raster, params[5], params[4]);
    item.world = {p.x(), p.y(), params[6] + home.z};
  }
  return item;
}

}  // namespace

RasterFrame raster_frame(const std::filesystem::path& tif) {
  Dataset d = open_dataset(tif);
  RasterFrame r;
  d->GetGeoTransform(r.gt);
  r.cols = d->GetRasterXSize();
  r.rows = d->GetRasterYSize();
  const OGRSpatialReference* s = d->GetSpatialRef();
  EXPECT_NE(s, nullptr) << tif << " has no CRS";
  r.crs.reset(s ? s->Clone() : new OGRSpatialReference());
  r.crs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return r;
}

size_t check_geopackage(const std::filesystem::path& gpkg, const RasterFrame& raster,
                        const std::vector<std::string>& layers) {
  GDALAllRegister();
  EXPECT_TRUE(OGRGeometryFactory::haveGEOS()) << "GDAL without GEOS cannot check validity";
  Dataset ds(static_cast<GDALDataset*>(
      GDALOpenEx(gpkg.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) {
    ADD_FAILURE() << gpkg << ": OGR cannot open it";
    return 0;
  }
  std::set<std::string> have;
  size_t checked = 0;
  for (OGRLayer* layer : ds->GetLayers()) {
    const std::string name = layer->GetName();
    have.insert(name);
    const OGRSpatialReference* crs = layer->GetSpatialRef();
    EXPECT_TRUE(crs && crs->IsSame(raster.crs.get())) << name << ": not in the raster's CRS";
    if (name != "bridges") {
      EXPECT_GT(layer->GetFeatureCount(), 0) << name << ": empty";
    }
    for (auto& f : *layer) {
      check_feature_geometry(f->GetGeometryRef(), name + " feature " + std::to_string(f->GetFID()));
      if (name == "poses") {
        const OGRPoint* p = f->GetGeometryRef()->toPoint();
        EXPECT_TRUE(
            in_cell(raster, p->getX(), p->getY(), f->GetFieldAsInteger64("col"), f->GetFieldAsInteger64("row"), 0))
            << "pose " << f->GetFID() << " is not in the cell it names";
      }
      ++checked;
    }
  }
  EXPECT_EQ(have, std::set<std::string>(layers.begin(), layers.end()));
  return checked;
}

size_t check_geojson(const std::filesystem::path& file, const RasterFrame& raster) {
  const json doc = json::parse(slurp(file));
  const std::string where = file.filename().string();
  EXPECT_EQ(doc.at("type"), "FeatureCollection") << where;
  EXPECT_FALSE(doc.contains("crs")) << where << ": RFC 7946 has no crs member";
  size_t n = 0;
  for (const json& f : doc.at("features")) {
    EXPECT_EQ(f.at("type"), "Feature") << where;
    check_geojson_geometry(f.at("geometry"), where + " feature " + std::to_string(n));
    const json& props = f.at("properties");
    if (props.contains("col") && f["geometry"]["type"] == "Point") {
      const json& c = f["geometry"]["coordinates"];
      const Point2 p = from_wgs84(raster, c[0], c[1]);
      // 8 decimals of a degree: within a millimetre or so of the exact position.
      EXPECT_TRUE(in_cell(raster, p.x(), p.y(), props["col"], props["row"], 0.01))
          << where << ": pose " << n << " is not in the cell it names";
    }
    ++n;
  }
  // And OGR reads it back with valid geometries.
  Dataset ds(static_cast<GDALDataset*>(
      GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  EXPECT_TRUE(ds) << where << ": OGR cannot open it";
  if (ds)
    for (OGRLayer* layer : ds->GetLayers())
      for (auto& f : *layer) check_feature_geometry(f->GetGeometryRef(), where + " (OGR)");
  return n;
}

DecodedMission read_qgc_plan(const std::filesystem::path& file, const RasterFrame& raster) {
  const json plan = json::parse(slurp(file));
  const std::string where = file.filename().string();
  DecodedMission out;
  std::set<std::string> keys;
  for (auto it = plan.begin(); it != plan.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys,
            (std::set<std::string>{"fileType", "geoFence", "groundStation", "mission", "rallyPoints", "version"}));
  EXPECT_EQ(plan.at("fileType"), "Plan");
  EXPECT_EQ(plan.at("version"), 1);
  EXPECT_TRUE(plan.at("groundStation").is_string());
  EXPECT_EQ(plan.at("geoFence"), json({{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}));
  EXPECT_EQ(plan.at("rallyPoints"), json({{"points", json::array()}, {"version", 2}}));
  const json& m = plan.at("mission");
  keys.clear();
  for (auto it = m.begin(); it != m.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys, (std::set<std::string>{"cruiseSpeed", "firmwareType", "globalPlanAltitudeMode", "hoverSpeed", "items",
                                         "plannedHomePosition", "vehicleType", "version"}));
  EXPECT_EQ(m.at("version"), 2);
  EXPECT_TRUE(m.at("firmwareType") == 12 || m.at("firmwareType") == 3);
  EXPECT_EQ(m.at("vehicleType"), 2);
  const json& home = m.at("plannedHomePosition");
  EXPECT_EQ(home.size(), 3u);
  const Point2 h = from_wgs84(raster, home[1], home[0]);
  out.home = {h.x(), h.y(), home[2].get<double>()};
  int jump = 1;
  for (const json& it : m.at("items")) {
    EXPECT_EQ(it.at("type"), "SimpleItem") << where;
    EXPECT_EQ(it.at("doJumpId"), jump++) << where;
    EXPECT_EQ(it.at("autoContinue"), true) << where;
    const json& params = it.at("params");
    EXPECT_EQ(params.size(), 7u) << where;
    std::vector<double> p;
    for (const json& v : params) p.push_back(v.is_null() ? std::nan("") : v.get<double>());
    const int frame = it.at("frame");
    if (frame == 3) {
      EXPECT_EQ(it.at("AltitudeMode"), 1) << where;
      EXPECT_EQ(it.at("Altitude").get<double>(), p[6]) << where;
      EXPECT_TRUE(it.at("AMSLAltAboveTerrain").is_null()) << where;
    }
    out.items.push_back(decode(it.at("command"), frame, p, raster, out.home));
  }
  EXPECT_FALSE(out.items.empty());
  if (!out.items.empty()) {
    EXPECT_EQ(out.items.front().command, 22) << where << ": does not start with a take-off";
    EXPECT_EQ(out.items.back().command, 21) << where << ": does not end with a landing";
  }
  return out;
}

DecodedMission read_wpl(const std::filesystem::path& file, const RasterFrame& raster) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "QGC WPL 110");
  DecodedMission out;
  for (int index = 0; std::getline(in, line); ++index) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string field; std::getline(s, field, '\t');) f.push_back(field);
    EXPECT_EQ(f.size(), 12u) << file << " line " << index + 2;
    if (f.size() != 12) break;
    EXPECT_EQ(std::stoi(f[0]), index);
    EXPECT_EQ(f[1], index == 0 ? "1" : "0");
    EXPECT_EQ(f[11], "1");
    std::vector<double> p;
    for (int k = 4; k < 11; ++k) p.push_back(std::stod(f[k]));
    if (index == 0) {
      EXPECT_EQ(std::stoi(f[2]), 0) << "item 0 must be the home position (absolute frame)";
      const Point2 h = from_wgs84(raster, p[5], p[4]);
      out.home = {h.x(), h.y(), p[6]};
      continue;
    }
    out.items.push_back(decode(std::stoi(f[3]), std::stoi(f[2]), p, raster, out.home));
  }
  return out;
}

}  // namespace gs::testing

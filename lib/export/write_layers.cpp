// Writing layers through OGR's GPKG and GeoJSON drivers.
#include <cpl_conv.h>
#include <gdal_priv.h>

#include <filesystem>

#include "core/error.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "export/gdal_dataset.h"
#include "export/layers.h"

namespace gs::exporter {

namespace {

// GDAL's configuration options for the duration of a write, restored afterwards (a test or a
// library user may have its own).
class ScopedConfig {
 public:
  ScopedConfig(const char* key, const char* value) : key_(key) {
    const char* old = CPLGetThreadLocalConfigOption(key, nullptr);
    if (old) old_ = old;
    had_ = old != nullptr;
    CPLSetThreadLocalConfigOption(key, value);
  }
  ~ScopedConfig() { CPLSetThreadLocalConfigOption(key_, had_ ? old_.c_str() : nullptr); }

 private:
  const char* key_;
  std::string old_;
  bool had_ = false;
};

Dataset create(const std::string& driver_name, const std::filesystem::path& temp, const std::string& path) {
  init_gdal();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driver_name.c_str());
  if (!driver) throw Error(path, "GDAL has no " + driver_name + " driver");
  Dataset ds(driver->Create(temp.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds) throw Error(path, "cannot create: " + gdal_message("GDAL failed"));
  return ds;
}

void write_layer(GDALDataset& ds, const Layer& layer, const Georeference& geo, char** options, bool drop_m,
                 const std::string& path) {
  OGRSpatialReference* srs = geo.crs().Clone();
  OGRwkbGeometryType type = drop_m ? OGR_GT_SetModifier(layer.type, OGR_GT_HasZ(layer.type), FALSE) : layer.type;
  OGRLayer* out = ds.CreateLayer(layer.name.c_str(), srs, type, options);
  srs->Release();
  if (!out) throw Error(path, "cannot create layer " + layer.name + ": " + gdal_message("GDAL failed"));
  for (const Field& f : layer.fields) {
    OGRFieldDefn defn(f.name.c_str(), f.type);
    if (out->CreateField(&defn) != OGRERR_NONE)
      throw Error(path, "cannot create field " + layer.name + "." + f.name + ": " + gdal_message("GDAL failed"));
  }
  // One transaction per layer: GeoPackage otherwise commits (and syncs) every feature.
  const bool transaction = out->StartTransaction() == OGRERR_NONE;
  for (const Feature& feature : layer.features) {
    auto f = std::unique_ptr<OGRFeature, void (*)(OGRFeature*)>(OGRFeature::CreateFeature(out->GetLayerDefn()),
                                                                OGRFeature::DestroyFeature);
    OGRGeometry* g = feature.geometry->clone();
    if (drop_m) g->setMeasured(FALSE);
    f->SetGeometryDirectly(g);
    for (size_t k = 0; k < feature.values.size(); ++k) {
      const FieldValue& v = feature.values[k];
      const int index = static_cast<int>(k);
      if (std::holds_alternative<std::monostate>(v))
        f->SetFieldNull(index);
      else if (auto* i = std::get_if<long long>(&v))
        f->SetField(index, static_cast<GIntBig>(*i));
      else if (auto* d = std::get_if<double>(&v))
        f->SetField(index, *d);
      else
        f->SetField(index, std::get<std::string>(v).c_str());
    }
    if (out->CreateFeature(f.get()) != OGRERR_NONE)
      throw Error(path, "cannot write a feature of " + layer.name + ": " + gdal_message("GDAL failed"));
  }
  if (transaction && out->CommitTransaction() != OGRERR_NONE)
    throw Error(path, "cannot write layer " + layer.name + ": " + gdal_message("GDAL failed"));
}

// Closing flushes what the driver still holds; GDAL 3.6's GDALClose reports a failure only as
// the last error.
void close(Dataset& ds, const std::string& path) {
  CPLErrorReset();
  GDALClose(ds.release());
  if (CPLGetLastErrorType() >= CE_Failure) throw Error(path, "cannot write: " + gdal_message("GDAL failed"));
}

}  // namespace

void write_geopackage(const std::string& path, const std::vector<Layer>& layers, const Georeference& geo) {
  // GeoPackage records when each table changed (gpkg_contents.last_change); a fixed date keeps
  // the same inputs giving the same bytes. Nothing else in the file depends on the time.
  ScopedConfig date("OGR_CURRENT_DATE", "2000-01-01T00:00:00.000Z");
  // The rename makes the write atomic; SQLite's rollback journal would only leave a second
  // temporary (".<stem>.tmp.<pid>.gpkg-journal") behind a stopped write.
  ScopedConfig journal("OGR_SQLITE_JOURNAL", "MEMORY");
  AtomicFile file(path);
  Dataset ds = create("GPKG", file.temporary(), path);
  for (const Layer& layer : layers) write_layer(*ds, layer, geo, nullptr, false, path);
  close(ds, path);
  file.commit();
}

std::vector<std::string> write_geojson(const std::string& dir, const std::string& prefix,
                                       const std::vector<Layer>& layers, const Georeference& geo) {
  std::vector<std::string> paths;
  // RFC 7946: WGS 84 longitude, latitude (the driver reprojects from the layer's CRS), right-hand
  // rings, no "crs" member; 8 decimals of a degree are about a millimetre.
  char** options = nullptr;
  options = CSLSetNameValue(options, "RFC7946", "YES");
  options = CSLSetNameValue(options, "COORDINATE_PRECISION", "8");
  options = CSLSetNameValue(options, "WRITE_NAME", "YES");
  try {
    for (const Layer& layer : layers) {
      const std::string path = (std::filesystem::path(dir) / (prefix + "-" + layer.name + ".geojson")).string();
      AtomicFile file(path);
      Dataset ds = create("GeoJSON", file.temporary(), path);
      // RFC 7946 has no measures: the times of trajectories are in the waypoints layer.
      write_layer(*ds, layer, geo, options, true, path);
      close(ds, path);
      file.commit();
      paths.push_back(path);
    }
  } catch (...) {
    CSLDestroy(options);
    throw;
  }
  CSLDestroy(options);
  return paths;
}

}  // namespace gs::exporter

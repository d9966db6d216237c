#include "testing/geotiff_writer.h"

#include <stdexcept>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "testing/gdal_dataset.h"

namespace gs::testing {
namespace {

OGRSpatialReference parse_crs(const std::string& crs) {
  OGRSpatialReference srs;
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = longitude, as GeoTIFF stores it
  if (srs.SetFromUserInput(crs.c_str()) != OGRERR_NONE) throw std::runtime_error("bad CRS " + crs);
  return srs;
}

}  // namespace

void write_geotiff(const std::filesystem::path& path, const GeoTiffSpec& spec) {
  GDALAllRegister();
  if (spec.values.size() != static_cast<size_t>(spec.cols) * spec.rows)
    throw std::runtime_error("write_geotiff: values must hold cols x rows entries");
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw std::runtime_error("GDAL has no GTiff driver");
  const GDALDataType type = spec.float32 ? GDT_Float32 : GDT_Byte;
  Dataset out(driver->Create(path.c_str(), spec.cols, spec.rows, 1, type, nullptr));
  if (!out) throw std::runtime_error("cannot create " + path.string());
  if (spec.geotransform != std::array<double, 6>{}) {
    std::array<double, 6> gt = spec.geotransform;
    out->SetGeoTransform(gt.data());
  }
  if (!spec.crs.empty()) {
    const OGRSpatialReference srs = parse_crs(spec.crs);
    out->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = out->GetRasterBand(1);
  if (spec.has_no_data) band->SetNoDataValue(spec.no_data);
  if (!spec.palette.empty()) {
    GDALColorTable table(GPI_RGB);
    for (size_t i = 0; i < spec.palette.size(); ++i) {
      const GDALColorEntry e{spec.palette[i][0], spec.palette[i][1], spec.palette[i][2], 255};
      table.SetColorEntry(static_cast<int>(i), &e);
    }
    band->SetColorTable(&table);
    band->SetColorInterpretation(GCI_PaletteIndex);
  }
  std::vector<double> values = spec.values;
  if (band->RasterIO(GF_Write, 0, 0, spec.cols, spec.rows, values.data(), spec.cols, spec.rows, GDT_Float64, 0,
                     0) != CE_None)
    throw std::runtime_error("cannot write " + path.string());
}

bool has_same_crs(const std::filesystem::path& path, const std::string& crs) {
  const Dataset in = open_dataset(path);
  const OGRSpatialReference* srs = in->GetSpatialRef();
  const OGRSpatialReference expected = parse_crs(crs);
  return srs != nullptr && srs->IsSame(&expected) != 0;
}

std::vector<double> read_values(const std::filesystem::path& path) {
  const Dataset in = open_dataset(path);
  const int cols = in->GetRasterXSize(), rows = in->GetRasterYSize();
  std::vector<double> values(static_cast<size_t>(cols) * rows);
  if (in->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, cols, rows, values.data(), cols, rows, GDT_Float64, 0, 0) !=
      CE_None)
    throw std::runtime_error("cannot read " + path.string());
  return values;
}

}  // namespace gs::testing

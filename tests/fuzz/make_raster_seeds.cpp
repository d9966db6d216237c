// Writes the raster seeds of the fuzz corpus: small crops of a bundled map's elevation and class
// mask in the variants the readers meet (PNG 8/16-bit grey and colour; GeoTIFF 8/16-bit and float,
// striped and tiled, compressed or not, with and without georeferencing, one and three bands).
// Usage: fuzz-make-raster-seeds MAP_DIR PNG_OUT_DIR GEOTIFF_OUT_DIR
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/raster_io.h"

namespace {

// A 16 x 12 window at the corner (the border wall and free cells): small seeds keep the fuzzer fast.
const cv::Rect kWindow(0, 0, 16, 12);

void write_tiff(const std::string& path, const cv::Mat& image, GDALDataType type, bool georeferenced,
                std::initializer_list<const char*> options) {
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  char** opts = nullptr;
  for (const char* o : options) opts = CSLAddString(opts, o);
  int bands = image.channels();
  GDALDataset* ds = driver->Create(path.c_str(), image.cols, image.rows, bands, type, opts);
  CSLDestroy(opts);
  if (!ds) throw std::runtime_error("cannot create " + path);
  if (georeferenced) {
    double gt[6] = {500000, 0.2, 0, 5300000, 0, -0.2};
    ds->SetGeoTransform(gt);
    OGRSpatialReference srs;
    srs.importFromEPSG(32632);
    ds->SetSpatialRef(&srs);
  }
  std::vector<cv::Mat> planes;
  cv::split(image, planes);
  for (int b = 0; b < bands; ++b) {
    cv::Mat plane = planes[static_cast<size_t>(b)].clone();
    if (ds->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, image.cols, image.rows, plane.data, image.cols,
                                           image.rows, type, 0, 0) != CE_None)
      throw std::runtime_error("cannot write " + path);
  }
  GDALClose(ds);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s MAP_DIR PNG_OUT_DIR GEOTIFF_OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path map = argv[1], png = argv[2], tif = argv[3];
  std::filesystem::create_directories(png);
  std::filesystem::create_directories(tif);
  GDALAllRegister();

  cv::Mat elevation = cv::imread((map / "elevation.png").string(), cv::IMREAD_UNCHANGED);
  cv::Mat mask = cv::imread((map / "mask.png").string(), cv::IMREAD_COLOR);
  if (elevation.empty() || mask.empty()) {
    std::fprintf(stderr, "%s: needs elevation.png and mask.png\n", argv[1]);
    return 1;
  }
  cv::Mat e16, e8, e32, m = mask(kWindow).clone(), rgb;
  elevation(kWindow).convertTo(e16, CV_16U);
  cv::normalize(e16, e8, 0, 255, cv::NORM_MINMAX, CV_8U);
  e16.convertTo(e32, CV_32F, 0.01, -10);
  cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);

  cv::imwrite((png / "grey16.png").string(), e16);
  cv::imwrite((png / "grey8.png").string(), e8);
  cv::imwrite((png / "mask-colour.png").string(), m);
  cv::Mat with_alpha;
  cv::cvtColor(m, with_alpha, cv::COLOR_BGR2BGRA);
  cv::imwrite((png / "mask-alpha.png").string(), with_alpha);

  write_tiff((tif / "u16-deflate-georef.tif").string(), e16, GDT_UInt16, true, {"COMPRESS=DEFLATE"});
  write_tiff((tif / "u8-plain.tif").string(), e8, GDT_Byte, false, {});
  write_tiff((tif / "f32-lzw-tiled-georef.tif").string(), e32, GDT_Float32, true,
             {"COMPRESS=LZW", "TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"});
  write_tiff((tif / "rgb-packbits.tif").string(), rgb, GDT_Byte, true, {"COMPRESS=PACKBITS", "INTERLEAVE=PIXEL"});
  // What gs-polygonize and gs-cover write, through the project's own writer.
  gs::Grid<uint8_t> free_space(e8.cols, e8.rows);
  for (int r = 0; r < e8.rows; ++r)
    for (int c = 0; c < e8.cols; ++c) free_space.at(c, r) = e8.at<uint8_t>(r, c) > 128 ? 255 : 0;
  gs::GeoTransform geo;
  geo.origin_x = 0;
  geo.origin_y = 2.4;
  geo.resolution = 0.2;
  geo.crs = "EPSG:25832";
  gs::write_geotiff_u8((tif / "free-space.tif").string(), free_space, geo);
  return 0;
}

#include "core/raster_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <vector>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/input.h"
#include "core/output.h"

namespace gs {
namespace {

bool has_extension(const std::string& path, std::initializer_list<const char*> exts) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* e : exts)
    if (ext == e) return true;
  return false;
}

void check_size(const std::string& path, long long cols, long long rows, size_t max_cells) {
  if (cols <= 0 || rows <= 0) throw Error(path, "raster has no cells");
  if (static_cast<unsigned long long>(cols) * static_cast<unsigned long long>(rows) > max_cells)
    throw Error(path, std::to_string(cols) + " x " + std::to_string(rows) +
                          " cells exceed the limit of " + std::to_string(max_cells) +
                          " cells (see --max-cells)");
}

void require_file(const std::string& path) { require_input_file(path, "no such file"); }

// libpng reports a corrupt file on stderr by itself before OpenCV returns an empty image; the
// user gets our one line instead, so stderr is closed for the duration of the decode.
class StderrSilenced {
 public:
  StderrSilenced() : saved_(::dup(STDERR_FILENO)) {
    int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
  ~StderrSilenced() {
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }

 private:
  int saved_;
};

// The size a PNG declares in its IHDR chunk, read before OpenCV decodes (and allocates) it.
void check_png_header(const std::string& path, size_t max_cells) {
  unsigned char head[24];
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(head), sizeof head) ||
      std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) != 0 || std::memcmp(head + 12, "IHDR", 4) != 0)
    throw Error(path, "cannot decode image (corrupt or not a PNG)");
  auto be32 = [&](int at) {
    return (static_cast<unsigned long long>(head[at]) << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) |
           head[at + 3];
  };
  check_size(path, static_cast<long long>(be32(16)), static_cast<long long>(be32(20)), max_cells);
}

cv::Mat read_with_opencv(const std::string& path, int flags, size_t max_cells) {
  require_file(path);
  check_png_header(path, max_cells);
  cv::Mat image;
  try {
    StderrSilenced quiet;
    image = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw Error(path, "cannot decode image (corrupt or not a PNG)");
  }
  if (image.empty()) throw Error(path, "cannot decode image (corrupt or not a PNG)");
  check_size(path, image.cols, image.rows, max_cells);
  return image;
}

struct GdalHandle {
  GDALDataset* ds = nullptr;
  GdalHandle() = default;
  GdalHandle(GdalHandle&& o) noexcept : ds(o.ds) { o.ds = nullptr; }
  GdalHandle(const GdalHandle&) = delete;
  ~GdalHandle() {
    if (ds) GDALClose(ds);
  }
};

// Opens a raster read-only, refusing a missing file, an unknown format, a raster above the cell
// limit (before anything is allocated) and one without bands.
GdalHandle open_with_gdal(const std::string& path, size_t max_cells) {
  require_file(path);
  init_gdal();
  GdalHandle h;
  // GeoTIFF only (DESIGN: elevation and masks are PNG or GeoTIFF; PNG goes through OpenCV).
  // GDALOpen alone would try each of GDAL's ~200 drivers on whatever the file holds, among them
  // VRT, which reads other files named inside it.
  static const char* const drivers[] = {"GTiff", nullptr};
  h.ds = static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, drivers,
                                              nullptr, nullptr));
  if (!h.ds) throw Error(path, "cannot read raster: " + gdal_message("not a GeoTIFF"));
  check_size(path, h.ds->GetRasterXSize(), h.ds->GetRasterYSize(), max_cells);
  if (h.ds->GetRasterCount() < 1) throw Error(path, "raster has no bands");
  return h;
}

// "EPSG:4326 (WGS 84)", or the name alone when the CRS has no authority code.
std::string crs_label(const OGRSpatialReference& srs) {
  const char* code = srs.GetAuthorityCode(nullptr);
  const char* name = srs.GetAuthorityName(nullptr);
  const char* title = srs.GetName();
  std::string label = code && name ? std::string(name) + ":" + code : "";
  if (title && *title) label += label.empty() ? std::string("\"") + title + "\"" : std::string(" (") + title + ")";
  return label.empty() ? "without a name" : label;
}

// The CRS as map.json and the outputs carry it: "EPSG:n" when it has such a code, else its WKT on
// one line, so a local or custom CRS reaches free.tif and polygon.json instead of vanishing.
std::string crs_text(const OGRSpatialReference& srs) {
  const char* code = srs.GetAuthorityCode(nullptr);
  const char* name = srs.GetAuthorityName(nullptr);
  if (code && name) return std::string(name) + ":" + code;
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT2_2019", "MULTILINE=NO", nullptr};
  std::string text;
  if (srs.exportToWkt(&wkt, options) == OGRERR_NONE && wkt) text = wkt;
  CPLFree(wkt);
  return text;
}

// Heights and cells must be metres: a raster in degrees would be read as cells a degree wide.
// The suggested zone is the UTM zone of the raster's centre (GeoTIFF keeps longitude as x).
[[noreturn]] void refuse_geographic(const std::string& path, const OGRSpatialReference& srs, const double* gt,
                                    int cols, int rows) {
  std::string example;
  if (gt) {
    const double lon = gt[0] + 0.5 * cols * gt[1], lat = gt[3] + 0.5 * rows * gt[5];
    if (std::fabs(lon) <= 360 && std::fabs(lat) <= 90) {
      // Longitudes may be given beyond ±180 (0 to 360 east, say): fold them into zones 1 to 60.
      const double wrapped = std::fmod(std::fmod(lon + 180, 360) + 360, 360);
      const int zone = std::clamp(static_cast<int>(wrapped / 6) + 1, 1, 60);
      const std::filesystem::path p(path);
      const std::string out = (p.parent_path() / (p.stem().string() + "-utm" + p.extension().string())).string();
      example = ", e.g. gdalwarp -t_srs EPSG:" + std::to_string((lat >= 0 ? 32600 : 32700) + zone) + " " + path +
                " " + out;
    }
  }
  throw Error(path, "CRS " + crs_label(srs) + " is geographic (degrees); reproject it to a projected CRS in metres" +
                        example);
}

cv::Mat expand_palette(const std::string& path, const GdalHandle& h, const GDALColorTable& palette) {
  const GDALPaletteInterp kind = palette.GetPaletteInterpretation();
  if (kind != GPI_RGB && kind != GPI_Gray)
    throw Error(path, "colour palette is not RGB or grey (CMYK and HLS palettes are not supported)");
  const int cols = h.ds->GetRasterXSize(), rows = h.ds->GetRasterYSize();
  std::vector<int32_t> index(static_cast<size_t>(cols) * rows);
  if (h.ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, cols, rows, index.data(), cols, rows, GDT_Int32, 0, 0) !=
      CE_None)
    throw Error(path, "cannot read raster data: " + gdal_message("truncated or corrupt"));
  cv::Mat rgb(rows, cols, CV_8UC3);
  const int entries = palette.GetColorEntryCount();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int32_t i = index[static_cast<size_t>(r) * cols + c];
      if (i < 0 || i >= entries)
        throw Error(path, "cell (" + std::to_string(c) + ", " + std::to_string(r) + ") has colour index " +
                              std::to_string(i) + ", but the palette has " + std::to_string(entries) + " entries");
      const GDALColorEntry* e = palette.GetColorEntry(i);
      // A grey palette keeps its level in c1.
      const short g = kind == GPI_Gray ? e->c1 : e->c2, b = kind == GPI_Gray ? e->c1 : e->c3;
      rgb.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uint8_t>(e->c1), cv::saturate_cast<uint8_t>(g),
                                          cv::saturate_cast<uint8_t>(b));
    }
  return rgb;
}

}  // namespace

void init_gdal() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);  // errors are reported by us, once
  });
}

std::string gdal_message(const std::string& fallback) {
  std::string msg = CPLGetLastErrorMsg();
  CPLErrorReset();
  return msg.empty() ? fallback : msg;
}


// What a GeoTIFF's header says of its grid and CRS, refusing what read_height_raster refuses of
// it (rotated, non-square, south-up, geographic).
static RasterInfo geotiff_header(const std::string& path, const GdalHandle& h) {
  RasterInfo meta;
  int cols = h.ds->GetRasterXSize(), rows = h.ds->GetRasterYSize();
  meta.cols = cols;
  meta.rows = rows;
  meta.bands = h.ds->GetRasterCount();
  double gt[6];
  if (h.ds->GetGeoTransform(gt) == CE_None) {
    for (double v : gt)
      if (!std::isfinite(v)) throw Error(path, "georeferencing holds a number that is not finite");
    if (gt[2] != 0 || gt[4] != 0) throw Error(path, "rotated rasters are not supported");
    if (!(gt[1] > 0) || std::fabs(std::fabs(gt[5]) - gt[1]) > 1e-9 * gt[1])
      throw Error(path, "cells must be square with a positive size");
    if (gt[5] > 0) throw Error(path, "south-up rasters are not supported");
    meta.has_geotransform = true;
    meta.geo.origin_x = gt[0];
    meta.geo.origin_y = gt[3];
    meta.geo.resolution = gt[1];
  }
  if (const OGRSpatialReference* srs = h.ds->GetSpatialRef()) {
    if (srs->IsGeographic()) refuse_geographic(path, *srs, meta.has_geotransform ? gt : nullptr, cols, rows);
    meta.geo.crs = crs_text(*srs);
  }
  return meta;
}

RasterInfo read_height_raster_info(const std::string& path, size_t max_cells) {
  if (has_extension(path, {".png"})) {
    require_file(path);
    return RasterInfo{};  // a PNG carries no georeferencing (its size is not needed here)
  }
  return geotiff_header(path, open_with_gdal(path, max_cells));
}

Grid<float> read_height_raster(const std::string& path, RasterInfo* info, size_t max_cells) {
  RasterInfo local;
  RasterInfo& meta = info ? *info : local;
  if (has_extension(path, {".png"})) {
    cv::Mat image = read_with_opencv(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE, max_cells);
    if (image.depth() != CV_8U && image.depth() != CV_16U)
      throw Error(path, "PNG must be 8 or 16 bits per sample");
    Grid<float> grid(image.cols, image.rows);
    for (int r = 0; r < image.rows; ++r)
      for (int c = 0; c < image.cols; ++c)
        grid.at(c, r) = image.depth() == CV_8U ? image.at<uint8_t>(r, c) : image.at<uint16_t>(r, c);
    meta = RasterInfo{image.cols, image.rows, 1, false, {}};
    return grid;
  }
  GdalHandle h = open_with_gdal(path, max_cells);
  meta = geotiff_header(path, h);
  const int cols = meta.cols, rows = meta.rows;
  CPLErrorReset();
  GDALRasterBand* band = h.ds->GetRasterBand(1);
  if (band->GetColorInterpretation() == GCI_PaletteIndex || band->GetColorTable())
    throw Error(path, "band 1 is a colour palette (its values are colour indices, not heights); "
                      "give the heights as a grey raster");
  int has_no_data = 0;
  const double no_data = band->GetNoDataValue(&has_no_data);
  // Read as doubles, row by row, so the NoData value compares exactly as the file states it
  // (a Float64 NoData such as -1e300 has no float twin).
  Grid<float> grid(cols, rows);
  std::vector<double> line(static_cast<size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    if (band->RasterIO(GF_Read, 0, r, cols, 1, line.data(), cols, 1, GDT_Float64, 0, 0) != CE_None)
      throw Error(path, "cannot read raster data: " + gdal_message("truncated or corrupt"));
    for (int c = 0; c < cols; ++c) {
      const double v = line[static_cast<size_t>(c)];
      const bool missing = std::isnan(v) || (has_no_data && v == no_data);
      constexpr float inf = std::numeric_limits<float>::infinity();
      // Beyond float's range the height is not finite for us either (and load_map says so).
      grid.at(c, r) = missing ? std::numeric_limits<float>::quiet_NaN()
                      : std::fabs(v) > std::numeric_limits<float>::max() ? (v > 0 ? inf : -inf)
                                                                       : static_cast<float>(v);
    }
  }
  return grid;
}

cv::Mat read_rgb_raster(const std::string& path, size_t max_cells) {
  if (has_extension(path, {".png"})) {
    cv::Mat bgr = read_with_opencv(path, cv::IMREAD_COLOR, max_cells);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb;
  }
  GdalHandle h = open_with_gdal(path, max_cells);
  int cols = h.ds->GetRasterXSize(), rows = h.ds->GetRasterYSize();
  int bands = h.ds->GetRasterCount();
  // The mask is read by colour, so a palette mask means the colours its indices stand for.
  if (const GDALColorTable* palette = h.ds->GetRasterBand(1)->GetColorTable()) return expand_palette(path, h, *palette);
  cv::Mat rgb(rows, cols, CV_8UC3);
  std::vector<uint8_t> plane(static_cast<size_t>(cols) * rows);
  for (int b = 0; b < 3; ++b) {
    GDALRasterBand* band = h.ds->GetRasterBand(std::min(b + 1, bands));
    if (band->RasterIO(GF_Read, 0, 0, cols, rows, plane.data(), cols, rows, GDT_Byte, 0, 0) != CE_None)
      throw Error(path, "cannot read raster data: " + gdal_message("truncated or corrupt"));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) rgb.at<cv::Vec3b>(r, c)[b] = plane[static_cast<size_t>(r) * cols + c];
  }
  return rgb;
}

namespace {

template <class T>
void write_geotiff(const std::string& path, const Grid<T>& grid, const GeoTransform& geo, GDALDataType type,
                   const RasterStyle& style) {
  init_gdal();
  AtomicFile file(path);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw Error(path, "GDAL has no GeoTIFF driver");
  char** options = nullptr;
  options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
  GDALDataset* ds = driver->Create(file.temporary().c_str(), grid.cols, grid.rows, 1, type, options);
  CSLDestroy(options);
  if (!ds) throw Error(path, "cannot create: " + gdal_message("GDAL failed"));
  double gt[6] = {geo.origin_x, geo.resolution, 0, geo.origin_y, 0, -geo.resolution};
  ds->SetGeoTransform(gt);
  if (!geo.crs.empty()) {
    OGRSpatialReference srs;
    if (srs.SetFromUserInput(geo.crs.c_str()) == OGRERR_NONE) ds->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (!style.description.empty()) band->SetDescription(style.description.c_str());
  if (style.no_data) band->SetNoDataValue(*style.no_data);
  if (!style.classes.empty()) {
    GDALColorTable colours;
    for (const RasterClass& c : style.classes) {
      const GDALColorEntry e{c.r, c.g, c.b, 255};
      colours.SetColorEntry(c.value, &e);
      band->SetMetadataItem(("CLASS_" + std::to_string(c.value)).c_str(), c.name.c_str());
    }
    band->SetColorTable(&colours);
  }
  CPLErr err = band->RasterIO(GF_Write, 0, 0, grid.cols, grid.rows,
                                              const_cast<T*>(grid.data.data()), grid.cols, grid.rows,
                                              type, 0, 0);
  GDALClose(ds);
  if (err != CE_None) throw Error(path, "cannot write: " + gdal_message("GDAL failed"));
  file.commit();
}

}  // namespace

void write_geotiff_u8(const std::string& path, const Grid<uint8_t>& grid, const GeoTransform& geo,
                      const RasterStyle& style) {
  write_geotiff(path, grid, geo, GDT_Byte, style);
}

void write_geotiff_u16(const std::string& path, const Grid<uint16_t>& grid, const GeoTransform& geo,
                       const RasterStyle& style) {
  write_geotiff(path, grid, geo, GDT_UInt16, style);
}

void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw Error(path, "cannot encode PNG");
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace gs

#include "testing/raster_freiburg.h"

#include <gdal_priv.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "testing/gdal_dataset.h"

namespace gs::testing {
namespace {

std::vector<uint8_t> read_band(GDALDataset& d, int band, const std::string& name) {
  const int w = d.GetRasterXSize(), h = d.GetRasterYSize();
  std::vector<uint8_t> buf(static_cast<size_t>(w) * h);
  if (d.GetRasterBand(band)->RasterIO(GF_Read, 0, 0, w, h, buf.data(), w, h, GDT_Byte, 0, 0) !=
      CE_None)
    throw Error(name, "cannot read band " + std::to_string(band));
  return buf;
}

}  // namespace

FreiburgMap read_freiburg(const std::filesystem::path& dir) {
  FreiburgMap m;
  {
    const auto path = dir / "elevation.tif";
    Dataset d = open_dataset(path);
    const int w = d->GetRasterXSize(), h = d->GetRasterYSize();
    const std::vector<uint8_t> grey = read_band(*d, 1, path.string());
    m.height = Grid<float>(w, h);
    for (size_t i = 0; i < grey.size(); ++i) m.height.data[i] = static_cast<float>(grey[i] * 0.05);
    double gt[6] = {0, 1, 0, 0, 0, -1};
    m.geo.resolution = 0.15;
    if (d->GetGeoTransform(gt) == CE_None) {
      m.geo.origin_x = gt[0];
      m.geo.origin_y = gt[3];
    }
  }
  {
    const auto path = dir / "mask.tif";
    Dataset d = open_dataset(path);
    const int w = d->GetRasterXSize(), h = d->GetRasterYSize();
    if (w != m.height.cols || h != m.height.rows) throw Error(path.string(), "size differs");
    if (d->GetRasterCount() < 3) throw Error(path.string(), "needs at least 3 bands");
    m.mask = cv::Mat(h, w, CV_8UC4, cv::Scalar(0, 0, 0, 255));
    for (int b = 1; b <= std::min(4, d->GetRasterCount()); ++b) {
      const std::vector<uint8_t> v = read_band(*d, b, path.string());
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) m.mask.ptr<uint8_t>(r)[c * 4 + b - 1] = v[static_cast<size_t>(r) * w + c];
    }
  }
  return m;
}

MapSpec freiburg_spec() {
  MapSpec s;
  s.name = "freiburg";
  s.height_scale = 0.05;
  s.height_classification = false;
  s.grow_obstacles = 1;
  s.border = 2;
  s.start = Cell{10, 10};
  return s;
}

Mission freiburg_mission() {
  Mission m;
  // The authors' 10 cells², 10 cells and 40 cells² at 0.15 m per cell.
  m.alpha = 0.225;
  m.epsilon = 1.5;
  m.min_hole_area = 0.9;
  return m;
}

}  // namespace gs::testing

#pragma once
// A GDAL dataset that closes itself, for the test helpers that read or write GeoTIFFs directly.
#include <gdal_priv.h>

#include <filesystem>
#include <memory>

#include "core/error.h"

namespace gs::testing {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

// Opens any raster GDAL reads; throws gs::Error when it cannot.
inline Dataset open_dataset(const std::filesystem::path& p) {
  GDALAllRegister();
  Dataset d(static_cast<GDALDataset*>(GDALOpen(p.string().c_str(), GA_ReadOnly)));
  if (!d) throw Error(p.string(), "cannot open with GDAL");
  return d;
}

}  // namespace gs::testing

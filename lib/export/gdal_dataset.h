#pragma once
// A GDAL dataset that closes itself (the vector writers and the polygonizer of export/).
#include <gdal_priv.h>

#include <memory>

namespace gs::exporter {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

}  // namespace gs::exporter

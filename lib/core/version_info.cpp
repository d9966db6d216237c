#include "core/version_info.h"

#include <CGAL/version.h>
#include <gdal.h>

#include <Eigen/Core>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/version.hpp>

#include "core/git_commit.h"  // generated at build time; only this file includes it
#include "core/version.h"

namespace gs {

const char* git_commit() { return kGitCommit; }

std::string version_text(const std::string& tool) {
  std::string text = tool + " " + kVersion + "\n";
  text += std::string("commit  ") + kGitCommit + "\n";
  text += std::string("CGAL    ") + CGAL_VERSION_STR + "\n";
  const std::string gdal_runtime = GDALVersionInfo("RELEASE_NAME");
  text += "GDAL    " + gdal_runtime;
  if (gdal_runtime != GDAL_RELEASE_NAME) text += std::string(" (built against ") + GDAL_RELEASE_NAME + ")";
  text += "\n";
  const std::string opencv_runtime = cv::getVersionString();
  text += "OpenCV  " + opencv_runtime;
  if (opencv_runtime != CV_VERSION) text += std::string(" (built against ") + CV_VERSION + ")";
  text += "\n";
  text += "Eigen   " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
          std::to_string(EIGEN_MINOR_VERSION);
  return text;
}

}  // namespace gs

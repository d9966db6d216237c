#pragma once
// Mission parameters (gs-mission/2) and map description (gs-map/2). Every length is in metres and
// every area in m²; the raster algorithms' cell counts are derived once, at loading, from the
// map's resolution (map_io.h: alpha_in_cells, cells_at_least). Defaults are documented in
// docs/formats.md and in schemas/mission.schema.json and map.schema.json.
#include <optional>
#include <string>

#include "core/raster.h"

namespace gs {

struct Mission {
  // Sensing
  double flight_height = 6.0;   // h_r: UAV height above the ground, metres
  double sensor_range = 4.2;    // s_range: horizontal detection range, metres
  double target_height = 0.2;   // h_t: height of a target's top above the ground, metres
  // Polygons
  // The defaults are the authors' Freiburg values (10 cells², 10 cells, 40 cells² at 0.15 m).
  double alpha = 0.225;         // alpha shape parameter, a squared radius, m²
  double epsilon = 1.5;         // Douglas–Peucker tolerance, metres
  double min_hole_area = 0.9;   // holes with a smaller area are dropped, m²
  // Sweep
  double line_step = 0;         // δ: max Hausdorff distance between consecutive lines, metres;
                                // 0 = sensor_range / 2
  // Cover
  double cover_margin = 0.5;    // a pose covers only cells within sensor_range − margin, metres
  double cover_band = 0;        // half-width of the band beside each line that must be seen, metres
  // Flight
  double max_speed = 1.0;       // m/s
  double max_acceleration = 1.0;  // m/s²
  double clearance = 1.0;       // minimum height above terrain along a transfer, metres

  double delta() const { return line_step > 0 ? line_step : sensor_range / 2; }
};

enum class ElevationEncoding { metres, scaled };

// How the map's elevation raster and optional class mask are read and classified.
struct MapSpec {
  std::string name;
  std::string elevation_path;    // resolved against the map.json's folder
  double height_scale = 1.0;     // metres per raster unit (grey level)
  double height_offset = 0.0;    // metres added after scaling
  std::optional<double> resolution;  // metres per cell; from the GeoTIFF when absent
  std::optional<std::pair<double, double>> origin;  // top-left corner; from the GeoTIFF when absent
  std::string crs;
  // WGS 84 latitude and longitude (degrees) of world point (0, 0), for a map without a CRS: it
  // places the map on the earth for gs-export (a local transverse Mercator centred there).
  struct GeographicOrigin {
    double lat = 0, lon = 0;
  };
  std::optional<GeographicOrigin> geographic_origin;
  // Classification (DESIGN §3)
  bool height_classification = true;
  double wall_height = 1.0;   // metres
  double flat_height = 0.3;   // metres
  double grow_m = 0.15;       // metres by which non-traversable cells are grown
  double border_m = 0.3;      // metres around the image that count as wall
  // The same two in whole cells: set by load_map from the resolution (cells_at_least), or directly
  // by code that classifies a raster of its own.
  int grow_obstacles = 1;
  int border = 2;
  // Class mask
  std::string mask_path;      // empty: none
  int mask_wall_threshold = 100;  // a cell is wall unless R, G and B are all > threshold
  bool mask_vegetation = true;    // green (R < 120, G > 200, B < 120) = vegetation
  double shrub_height = 0.5;  // metres that vegetation adds to what blocks sight
  // Start of the reachable free space
  std::optional<Cell> start;
  std::string mission_path;   // default mission for this map, may be empty
};

}  // namespace gs

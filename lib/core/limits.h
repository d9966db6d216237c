#pragma once
// Ceilings on input size that turn an input too large for memory (or for a lifetime of
// computing) into one clear error line. Defaults and the memory they allow are documented in
// docs/formats.md ("Limits"); --max-cells and --max-vertices raise or lower them.
#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

namespace gs {

// Raster cells (elevation and mask) any tool reads: 16.8 M cells, 27 times Freiburg's 0.63 M.
// Checked against the size a file declares, before its pixels are allocated.
inline constexpr size_t kDefaultMaxCells = size_t{16} << 20;
// Vertices of the polygon gs-simplify reads (the alpha shape: outer ring and holes).
inline constexpr size_t kDefaultMaxPolygonVertices = 1'000'000;
// Vertices of the bridged polygon gs-sweep reads: its tables grow with the square of this.
inline constexpr size_t kDefaultMaxSweepVertices = 2'000;

// The farthest the sensor model (visibility's ray table) reaches, in cells: check_mission_for_map
// (map_io.h) turns it into metres at the map's resolution.
inline constexpr double kMaxSensorRangeCells = 250;

// Throws gs::Error("<file>: <n> vertices exceed the limit of <limit> (see --max-vertices)").
void check_vertex_limit(const std::string& file, size_t vertices, size_t limit);

// --max-cells N (default kDefaultMaxCells) for tools that read a map.
CLI::Option* add_max_cells_option(CLI::App& app, size_t& max_cells);
// --max-vertices N with the given default.
CLI::Option* add_max_vertices_option(CLI::App& app, size_t& max_vertices, const std::string& what);

}  // namespace gs

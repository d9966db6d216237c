#include "core/limits.h"

#include "core/cli.h"
#include "core/error.h"

namespace gs {

void check_vertex_limit(const std::string& file, size_t vertices, size_t limit) {
  if (vertices > limit)
    throw Error(file, std::to_string(vertices) + " vertices exceed the limit of " + std::to_string(limit) +
                          " (see --max-vertices)");
}

CLI::Option* add_max_cells_option(CLI::App& app, size_t& max_cells) {
  return app
      .add_option("--max-cells", max_cells,
                  "Refuse rasters with more cells than this (elevation and mask), before reading them")
      ->check(positive_number())
      ->capture_default_str();
}

CLI::Option* add_max_vertices_option(CLI::App& app, size_t& max_vertices, const std::string& what) {
  return app.add_option("--max-vertices", max_vertices, "Refuse " + what + " with more vertices than this")
      ->check(positive_number())
      ->capture_default_str();
}

}  // namespace gs

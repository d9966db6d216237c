#pragma once
// A brute-force reference for detection sets, written from the definition in
// lib/visibility/detection.h alone: every target its own Bresenham ray (incremental error form),
// every intermediate cell compared with the sight line's height directly. O(n) per pair; for
// tests only.
#include <vector>

#include "core/raster.h"

namespace gs::testing {

// The Bresenham ray a → b, both ends included, written into `ray` (cleared first).
void reference_ray(Cell a, Cell b, std::vector<Cell>& ray);
std::vector<Cell> reference_ray(Cell a, Cell b);

// Is a target at q detected by a UAV at p? `ray` is scratch space.
bool reference_detects(const Terrain25D& t, double flight_height, double sensor_range,
                       double target_height, Cell p, Cell q, std::vector<Cell>& ray);

}  // namespace gs::testing

#pragma once
// The colours every picture of gs-render shares (docs/render.md lists them). OpenCV order: B, G, R.
#include <opencv2/core.hpp>

namespace gs::render {

using Colour = cv::Vec3b;  // B, G, R

inline cv::Scalar scalar(Colour c) { return cv::Scalar(c[0], c[1], c[2]); }
inline Colour rgb(int r, int g, int b) {
  return Colour(static_cast<uint8_t>(b), static_cast<uint8_t>(g), static_cast<uint8_t>(r));
}

namespace colour {
// Terrain classes of the base map.
inline const Colour wall = rgb(92, 38, 46);        // dark maroon, not shaded
inline const Colour obstacle = rgb(196, 128, 70);  // clay brown, not shaded
inline const Colour vegetation = rgb(84, 160, 72); // green, hill-shaded
inline const Colour outside = rgb(200, 200, 200);  // traversable but not in E, hill-shaded grey
// Ground elevation ramp of E (low → high), hill-shaded.
inline const Colour ground_low = rgb(226, 236, 206);
inline const Colour ground_mid = rgb(232, 214, 160);
inline const Colour ground_high = rgb(196, 160, 118);
// Polygons.
inline const Colour polygon_outer = rgb(30, 96, 220);   // alpha-shape outer ring
inline const Colour polygon_hole = rgb(128, 60, 200);   // alpha-shape holes
inline const Colour simple_ring = rgb(20, 20, 30);      // simplified rings
inline const Colour bridge = rgb(255, 140, 0);          // artificial bridge edges
// Sweep and contamination.
inline const Colour cleared = rgb(70, 190, 110);
inline const Colour contaminated = rgb(220, 60, 60);
inline const Colour current_line = rgb(20, 20, 20);
// Annotation.
inline const Colour background = rgb(255, 255, 255);
inline const Colour text = rgb(25, 25, 25);
inline const Colour muted_text = rgb(100, 100, 100);
inline const Colour panel_frame = rgb(150, 150, 150);
inline const Colour outline = rgb(15, 15, 15);
}  // namespace colour

// Qualitative colour of UAV (or pose) `i`: ten fixed, well separated colours, then generated hues.
Colour palette(int i);
// Sequential ramp for f ∈ [0, 1] (dark violet → blue → green → yellow), for steps and time.
Colour ramp(double f);
// Elevation tint for f ∈ [0, 1] (ground_low → ground_mid → ground_high).
Colour ground_ramp(double f);
// a·(1 − t) + b·t per channel.
Colour mix(Colour a, Colour b, double t);
// Scales a colour's brightness by `factor`, saturating.
Colour shade(Colour c, double factor);
// The colour's luminance as a grey (Rec. 601 weights), mixed toward white by `fade`: the neutral
// map under red/green overlays.
Colour muted(Colour c, double fade);

}  // namespace gs::render

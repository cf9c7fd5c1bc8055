#pragma once
// Laboratory-style strain gauges from particle positions (docs/model.md section 7; analysis reads the
// System and never writes it). Bands of particles along the four faces of the specimen's
// bounding box, chosen once from the initial centroids:
//   longitudinal strain = (mean y-displacement of the top band - that of the bottom band)
//                         / initial distance between the two bands' mean heights
//   lateral strain      = (mean x-displacement of the right band - that of the left band)
//                         / initial distance between the two bands' mean abscissae
// Engineering strains, negative in compression; the ratio is -lateral / longitudinal.
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {
struct System;

struct GaugeBands {
  std::vector<std::uint32_t> top, bottom, left, right;
  double initialHeight = 0.0;  // between the mean initial heights of top and bottom bands [m]
  double initialWidth = 0.0;   // between the mean initial abscissae of right and left bands [m]
};

// Bands of depth `bandDepth` [m] inside the bounding box [lo, hi] of the specimen.
GaugeBands makeGaugeBands(const System& system, Vec2 lo, Vec2 hi, double bandDepth);

struct GaugeStrains {
  double longitudinal = 0.0;  // [-]
  double lateral = 0.0;       // [-]
  double ratio = 0.0;         // -lateral / longitudinal [-], 0 while longitudinal is 0
};

GaugeStrains measureGauges(const System& system, const GaugeBands& bands);

}  // namespace polycrack

#pragma once
// Concrete's coarse aggregates (docs/model.md, "Mesostructure"): random convex polygons graded by
// a Fuller curve and placed without overlap by a seeded take-and-place (Wang, Kwan and Chan 1999;
// Wriggers and Moftah 2006).
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// The take-and-place's tries per aggregate before it gives up (and the generator refuses the
// area fraction).
inline constexpr int kAggregatePlacingTries = 20000;

// Fuller's sieve curve of the modelled (coarse) fraction between D_min and D_max, by area: the
// share of the aggregate area with sieve size below D [-],
//   F(D) = (D^n - D_min^n) / (D_max^n - D_min^n),  D in [D_min, D_max]
// (Fuller and Thompson 1907: P(D) = (D / D_max)^n of the whole grading; the fraction below D_min
// is part of the mortar). 0 below D_min, 1 above D_max.
double fullerAreaPassing(double sieveSize, const MesostructureParameters& parameters);

// The sieve size D [m] of a convex polygon: its least width, min over edges of the largest
// distance of a vertex from the edge's line (the least width of a convex polygon lies across
// one of its edges; Houle and Toussaint 1988). The square mesh of side D just passes it.
double leastWidth(const std::vector<Vec2>& convexCcw);

// Distance [m] between two convex CCW polygons: 0 when they overlap or touch (no separating
// edge normal, the separating axis theorem), else the least distance between their edges.
double convexDistance(const std::vector<Vec2>& p, const std::vector<Vec2>& q);

// Least distance [m] between a convex polygon and the boundary of the simple polygon `outline`:
// the least distance between their edges (0 when they cross).
double distanceToBoundary(const std::vector<Vec2>& convexCcw, const std::vector<Vec2>& outline);

// Draws and places the aggregates of `parameters` in the CCW `outline`. Reproducible bit for bit from mesostructure.seed (one stream,
// fixed draw order). Steps:
//  1. sizes by number from the density p(D) ~ D^(n-3) on [D_min, D_max], whose area-weighted
//     distribution (area ~ D^2) is F(D) above; by inversion, m = n - 2:
//       D = (D_min^m + u (D_max^m - D_min^m))^(1/m),  u uniform in [0, 1);
//     each a random convex polygon of least width D (aggregates.cpp: vertices on an ellipse of
//     axis ratio uniform in [1, elongation], count and jitter from the angularity, random
//     orientation); drawn while the summed area stays within area_fraction x outline area (a
//     draw that would exceed it is discarded; 100 discards in a row end the drawing, so the
//     placed fraction falls short of the target by less than ~ one smallest aggregate);
//  2. largest area first, each tried at up to kAggregatePlacingTries uniform random places in the
//     outline's bounding box, accepted at distance >= g from the outline and every placed one.
// Throws SpecimenError "mesostructure.area_fraction: ..." when an aggregate finds no place.
// The packing limit (measured, docs/model.md): D_max / D_min = 4, default shapes, a 150 mm
// square, 5 seeds each: every seed placed up to 0.60 at g = 0.1 D_min, 0.50 at 0.2, 0.45 at 0.3,
// 0.35 at 0.5.
std::vector<Aggregate> placeAggregates(const std::vector<Vec2>& outline, const MesostructureParameters& parameters);

}  // namespace polycrack

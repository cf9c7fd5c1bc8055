#pragma once
// The convex hull of a point set (the specimen generator's merge of cell pieces, and the
// aggregates' random polygons).
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

// Convex hull by Andrew's monotone chain (Andrew 1979), CCW, collinear points dropped, starting
// at the lowest-x (then lowest-y) point. Every hull vertex is one of the input points, bit for
// bit. Fewer than 3 distinct points are returned as they are (sorted, duplicates removed).
std::vector<Vec2> convexHull(std::vector<Vec2> points);

}  // namespace polycrack

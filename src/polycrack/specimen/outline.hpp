#pragma once
// The specimen outline: a simple polygon (convex or concave), MODEL.md section 2.
#include <string>
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

// Returns an empty string when `outline` is a simple polygon (at least 3 vertices, no repeated
// vertices, no two edges that cross or touch other than neighbours at their common vertex, and
// non-zero area); otherwise a one-line reason, e.g. "edges 0 and 2 cross at (0.5, 0.5)".
std::string outlineProblem(const std::vector<Vec2>& outline);

// The outline in counter-clockwise order (reversed if it was clockwise). Must be simple.
std::vector<Vec2> counterClockwise(std::vector<Vec2> outline);

// The axis-aligned rectangle [0, width] x [0, height], CCW.
std::vector<Vec2> rectangleOutline(double width, double height);

}  // namespace polycrack

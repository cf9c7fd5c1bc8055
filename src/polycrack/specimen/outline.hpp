#pragma once
// The specimen outline: a simple polygon (convex or concave), docs/model.md section 2.
#include <string>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/parameters.hpp"

namespace polycrack {

// Returns an empty string when `outline` is a simple polygon (at least 3 vertices, no repeated
// vertices, no two edges that cross or touch other than neighbours at their common vertex, and
// non-zero area); otherwise a one-line reason, e.g. "is not a simple polygon: edges 0 and 2
// intersect". Tolerances are relative to the outline's size (1e-12).
std::string outlineProblem(const std::vector<Vec2>& outline);

// The outline in counter-clockwise order (reversed if it was clockwise). Must be simple.
std::vector<Vec2> counterClockwise(std::vector<Vec2> outline);

// Whether `point` lies inside the simple polygon `outline` (either orientation): crossing number
// of a ray towards +x, with the half-open rule for vertices (an edge counts when exactly one end
// lies strictly above the ray's height). A point on the boundary may count either way.
bool outlineContains(const std::vector<Vec2>& outline, Vec2 point);

// The axis-aligned bounding box of the outline [m].
void outlineBounds(const std::vector<Vec2>& outline, Vec2* boxMin, Vec2* boxMax);

// The axis-aligned rectangle [0, width] x [0, height], CCW.
std::vector<Vec2> rectangleOutline(double width, double height);

// The disc of the Brazilian test: a regular polygon inscribed in the circle of diameter D about
// (D/2, D/2), CCW, its vertices at most a / 4 apart (at least 32, at most 4096), so that the cut
// of the lattice follows the circle to a sagitta below a / 100; a vertex at the top and the
// bottom of the circle (on the loaded diameter).
std::vector<Vec2> discOutline(double diameter, double particleSize);

// The three-point bending beam [0, width] x [0, height] with a rectangular notch at mid-span
// cut from the bottom face, `notchWidth` wide and `notchDepth` deep, CCW (eight vertices; the
// rectangle when notchDepth is 0).
std::vector<Vec2> notchedBeamOutline(double width, double height, double notchDepth, double notchWidth);

// The notch width of the parameters [m]: specimen.notch_width, or the particle size when it is 0.
double notchWidth(const SpecimenParameters& parameters);

}  // namespace polycrack

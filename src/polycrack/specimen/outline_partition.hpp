#pragma once
// The specimen outline cut into convex pieces, once per specimen (the first half of the particle
// trim, docs/model.md section 2 and paper Fig. 1c).
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct OutlinePiece {
  std::vector<Vec2> vertices;  // convex, CCW [m]
  Vec2 boxMin{};               // bounding box [m]
  Vec2 boxMax{};
};

// Convex pieces whose union is the outline, with disjoint interiors. Every piece vertex is an
// outline vertex (bit for bit: the cuts are diagonals, no point is constructed), so the piece
// areas sum to the outline area up to round-off. A convex outline is its own single piece.
// Otherwise CGAL's Partition_2 (exact predicates on the double coordinates): Greene's optimal
// convex partition (O(n^4), fewest pieces) up to 48 vertices, Hertel-Mehlhorn's approximation
// (at most 4x the fewest pieces, O(n log n)) above. Vertices where the outline runs straight on
// (zero turn) are dropped first; they change neither the outline nor its area.
// `ccwOutline` must be simple and counter-clockwise (outline.hpp).
std::vector<OutlinePiece> convexPartition(const std::vector<Vec2>& ccwOutline);

}  // namespace polycrack

#pragma once
// What the narrow phase remembers of a candidate pair from one step to the next (docs/model.md
// section 5 levels 0 and 3): the last separating direction, or the fact that the pair overlapped,
// and its clearance. A separated pair then usually needs no test at all
// (its clearance holds) or one separating-vector iteration, and a pair that overlapped goes
// straight to its overlap, from the edges where the outlines crossed (geometry/crossing_chain)
// when they are known. Held per slot of the neighbour list (contact/neighbour_list).
//
// The clearance c [m] of a pair found separated at an evaluation t_c by a gap g along some
// direction (the bounding circles' gap, or a separating vector's or axis' gap between the
// outlines):
//   c = T_i(t_c) + T_j(t_c) + g - margin,
// with T_i the path the points of particle i have travelled (contact/particle_travel): at a
// later evaluation t every vertex of i lies within T_i(t) - T_i(t_c) of where it was at t_c, so
// the pair is still separated while
//   T_i(t) + T_j(t) < c,
// and the narrow phase skips it (docs/model.md section 5 level 0). For a pair that overlapped with
// its crossing edges known, the same form with g the depth of its chain vertices inside the other
// polygon (geometry/crossing_chain ChainDepth): while it holds, the remembered crossings are
// checked without the chain's inside tests. 0 otherwise (T >= 0: nothing is skipped).
//
// 24 bytes: "overlapped" is a NaN in direction.x (a separating direction is always finite: the
// separating-vector test fails for a NaN iterate, edge normals and centre differences of finite
// polygons are finite), instead of a flag that would pad the record to 32 bytes; direction.y then
// holds the four crossing edges packed as a + 16 b + 256 c + 4096 d (each < kMaxPolygonVertices =
// 16; an integer below 2^16, exact in a double), or -1 when they are not known (the pair was
// clipped: its outlines did not cross exactly twice). The narrow phase reads and writes this
// record for every candidate pair every step.
#include <limits>

#include "polycrack/core/vec2.hpp"
#include "polycrack/geometry/crossing_chain.hpp"

namespace polycrack {

static_assert(kMaxPolygonVertices <= 16, "PairMemory packs an edge index into 4 bits");

struct PairMemory {
  Vec2 direction{};  // last separating direction; {0, 0}: none (start from the centre difference)
  double clearance = 0.0;  // [m] separated while travel_i + travel_j < clearance (see above)

  // The pair overlapped in the previous step.
  bool overlapped() const { return direction.x != direction.x; }  // NaN: the overlap mark
  // Overlapped, crossing edges not known.
  void markOverlapped() {
    direction = {std::numeric_limits<double>::quiet_NaN(), -1.0};
    clearance = 0.0;
  }
  // Overlapped, with the edges where the outlines crossed.
  void markOverlapped(CrossingEdges e) {
    const int packed = e.enterP | e.enterQ << 4 | e.exitP << 8 | e.exitQ << 12;
    direction = {std::numeric_limits<double>::quiet_NaN(), static_cast<double>(packed)};
    clearance = 0.0;
  }
  // The remembered crossing edges of an overlapped pair; false when none are known.
  bool crossings(CrossingEdges* e) const {
    if (!(direction.y >= 0.0 && direction.y < 65536.0)) return false;
    const int packed = static_cast<int>(direction.y);
    *e = {static_cast<std::uint8_t>(packed & 15), static_cast<std::uint8_t>(packed >> 4 & 15),
          static_cast<std::uint8_t>(packed >> 8 & 15), static_cast<std::uint8_t>(packed >> 12 & 15)};
    return true;
  }
};

}  // namespace polycrack

#pragma once
// What the narrow phase remembers of a candidate pair from one step to the next (docs/model.md
// section 5 level 3): the last separating direction, or the fact that the pair overlapped. A
// separated pair then usually needs one separating-vector iteration, and a pair that overlapped
// goes straight to clipping. Held per slot of the neighbour list (contact/neighbour_list).
//
// 16 bytes: "overlapped" is a NaN in direction.x (a separating direction is always finite: the
// separating-vector test fails for a NaN iterate, edge normals and centre differences of finite
// polygons are finite), instead of a flag that padded the record to 24 bytes. The narrow phase
// reads and writes this record for every candidate pair every step.
#include <limits>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct PairMemory {
  Vec2 direction{};  // last separating direction; {0, 0}: none (start from the centre difference)

  // The pair overlapped in the previous step.
  bool overlapped() const { return direction.x != direction.x; }  // NaN: the overlap mark
  void markOverlapped() { direction = {std::numeric_limits<double>::quiet_NaN(), 0.0}; }
};

}  // namespace polycrack

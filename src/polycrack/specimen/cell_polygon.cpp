#include "polycrack/specimen/cell_polygon.hpp"

#include <cmath>

#include "polycrack/core/assert.hpp"

namespace polycrack {
namespace {

// Checked in every build type (not a POLYCRACK_ASSERT): the buffer must never overflow.
inline void checkCapacity(int count) {
  if (count >= kMaxCellVertices) {
    detail::assertFailed("count < kMaxCellVertices", __FILE__, __LINE__,
                         "specimen: a cell polygon exceeded its vertex capacity");
  }
}

}  // namespace

void CellPolygon::assign(const Vec2* vertices, int count) {
  checkCapacity(count - 1);
  auto& buffer = buffers_[0];
  for (int i = 0; i < count; ++i) buffer[static_cast<std::size_t>(i)] = vertices[i];
  setFromBuffer(0, count);
}

bool CellPolygon::clip(Vec2 normal, Vec2 point) {
  const Vec2* in = buffers_[current_].data();
  double side[kMaxCellVertices];
  bool anyOutside = false;
  for (int k = 0; k < count_; ++k) {
    side[k] = dot(normal, in[k] - point);
    anyOutside |= side[k] > 0.0;
  }
  if (!anyOutside) return false;
  const int target = 1 - current_;
  Vec2* out = buffers_[target].data();
  int m = 0;
  for (int k = 0; k < count_; ++k) {
    const int k1 = k + 1 == count_ ? 0 : k + 1;
    const double sc = side[k];
    const double sn = side[k1];
    if (sc <= 0.0) {
      checkCapacity(m);
      out[m++] = in[k];
      if (sn > 0.0) {  // leaves the half-plane
        checkCapacity(m);
        out[m++] = in[k] + (sc / (sc - sn)) * (in[k1] - in[k]);
      }
    } else if (sn <= 0.0) {  // enters the half-plane
      checkCapacity(m);
      out[m++] = in[k] + (sc / (sc - sn)) * (in[k1] - in[k]);
    }
  }
  setFromBuffer(target, m);
  return true;
}

void CellPolygon::clipToConvex(const Vec2* piece, int n) {
  for (int j = 0; j < n && count_ > 0; ++j) {
    const Vec2 a = piece[j];
    const Vec2 e = piece[j + 1 == n ? 0 : j + 1] - a;
    // Outward normal of a CCW edge: its right-hand perpendicular.
    clip(Vec2{e.y, -e.x}, a);
  }
}

void CellPolygon::removeDegenerateVertices(double tolerance) {
  Vec2* v = buffers_[current_].data();
  int n = count_;
  bool changed = true;
  while (changed && n >= 3) {
    changed = false;
    for (int i = 0; i < n && n >= 3;) {
      const Vec2 prev = v[i == 0 ? n - 1 : i - 1];
      const Vec2 next = v[i + 1 == n ? 0 : i + 1];
      const Vec2 cur = v[i];
      bool drop = length(cur - prev) <= tolerance;
      if (!drop) {
        const Vec2 chord = next - prev;
        const double chordLength = length(chord);
        drop = chordLength <= tolerance || std::abs(cross(chord, cur - prev)) <= tolerance * chordLength;
      }
      if (drop) {
        for (int k = i; k + 1 < n; ++k) v[k] = v[k + 1];
        --n;
        changed = true;
      } else {
        ++i;
      }
    }
  }
  count_ = n;
}

}  // namespace polycrack

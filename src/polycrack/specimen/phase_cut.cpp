#include "polycrack/specimen/phase_cut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/geometry/convex_hull.hpp"
#include "polycrack/specimen/cell_polygon.hpp"
#include "polycrack/specimen/tolerances.hpp"
#include "polycrack/specimen/trim.hpp"

namespace polycrack {
namespace {

// A convex piece of the cut with its phase and aggregate (-1: mortar).
struct Piece {
  CellPolygon polygon;
  double area = 0.0;
  Phase phase = Phase::Mortar;
  std::int32_t aggregate = -1;
  double foreign = 0.0;  // [m^2] of its area cut as the other phase (merged slivers)
};

// Distance [m] of the point x from the convex CCW polygon v (0 inside).
double distanceToConvex(Vec2 x, const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  bool inside = true;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i], e = v[(i + 1) % n] - a;
    inside = inside && cross(e, x - a) >= 0.0;
    const double t = std::clamp(dot(x - a, e) / dot(e, e), 0.0, 1.0);
    least = std::min(least, length(x - (a + t * e)));
  }
  return inside ? 0.0 : least;
}

// Whether every vertex of `piece` lies within `reach` of the convex CCW polygon v.
bool within(const CellPolygon& piece, const std::vector<Vec2>& v, double reach) {
  for (int i = 0; i < piece.size(); ++i) {
    if (distanceToConvex(piece[i], v) >= reach) return false;
  }
  return true;
}

// Keeps the piece when it has area; `pieces` receives it.
void keepIfArea(CellPolygon piece, double vertexTolerance, double zeroArea, std::vector<CellPolygon>* pieces) {
  piece.removeDegenerateVertices(vertexTolerance);
  if (piece.size() >= 3 && signedArea(piece.data(), piece.size()) > zeroArea) pieces->push_back(piece);
}

// The convex hull of the union of two pieces when that union is convex (the hull has their
// summed area to kConvexUnion, as trim.hpp's merge), else false.
bool convexUnion(const Piece& p, const Piece& q, double vertexTolerance, CellPolygon* hullOut) {
  std::vector<Vec2> points(p.polygon.data(), p.polygon.data() + p.polygon.size());
  points.insert(points.end(), q.polygon.data(), q.polygon.data() + q.polygon.size());
  const std::vector<Vec2> hull = convexHull(std::move(points));
  const double hullArea = signedArea(hull.data(), static_cast<int>(hull.size()));
  if (hullArea > (p.area + q.area) * (1.0 + specimen_tolerance::kConvexUnion)) return false;
  hullOut->assign(hull.data(), static_cast<int>(hull.size()));
  hullOut->removeDegenerateVertices(vertexTolerance);
  return true;
}

// Merges every piece of area below `limits.area` into another piece of the same cell where their
// union is convex, the smallest sliver first, into the largest such partner, which keeps its
// phase and aggregate (so the sliver's area changes phase when the partner's differs). A piece
// of one aggregate never joins another's; a mortar sliver joins aggregate k only in a cell that
// meets no other aggregate and only when it lies within limits.maxGrowth (< min_gap / 2) of k,
// so an aggregate grows by less than half the least gap and two never touch. A sliver without a
// convex partner stays.
void absorbSlivers(std::vector<Piece>* pieces, const std::vector<Aggregate>& aggregates, const SliverLimits& limits,
                   double vertexTolerance, SliverMerges* merges) {
  bool twoAggregates = false;  // the cell meets more than one aggregate
  for (const Piece& p : *pieces) {
    twoAggregates = twoAggregates || (p.aggregate >= 0 && p.aggregate != pieces->front().aggregate);
  }
  std::vector<std::uint8_t> stays(pieces->size(), 0);
  for (;;) {
    std::size_t sliver = pieces->size();
    for (std::size_t k = 0; k < pieces->size(); ++k) {
      if (stays[k] == 0 && (*pieces)[k].area < limits.area &&
          (sliver == pieces->size() || (*pieces)[k].area < (*pieces)[sliver].area)) {
        sliver = k;
      }
    }
    if (sliver == pieces->size()) break;
    const Piece& s = (*pieces)[sliver];
    std::size_t partner = pieces->size();
    CellPolygon merged, candidate;
    for (std::size_t k = 0; k < pieces->size(); ++k) {
      const Piece& q = (*pieces)[k];
      if (k == sliver || (partner < pieces->size() && q.area <= (*pieces)[partner].area)) continue;
      if (q.aggregate >= 0 && q.aggregate != s.aggregate) {
        if (s.aggregate >= 0 || twoAggregates) continue;  // into another aggregate never
        if (!within(s.polygon, aggregates[static_cast<std::size_t>(q.aggregate)].vertices, limits.maxGrowth)) continue;
      }
      if (convexUnion(s, q, vertexTolerance, &candidate)) {
        partner = k;
        merged = candidate;
      }
    }
    if (partner == pieces->size()) {
      stays[sliver] = 1;
      ++merges->kept;
      continue;
    }
    Piece& q = (*pieces)[partner];
    ++merges->count;
    // The sliver's own area is foreign to a partner of the other phase, its foreign area native.
    q.foreign += q.phase == s.phase ? s.foreign : s.area - s.foreign;
    q.polygon = merged;
    q.area = signedArea(merged.data(), merged.size());
    pieces->erase(pieces->begin() + static_cast<std::ptrdiff_t>(sliver));
    stays.erase(stays.begin() + static_cast<std::ptrdiff_t>(sliver));
  }
  for (const Piece& p : *pieces) (p.phase == Phase::Mortar ? merges->toMortar : merges->toAggregate) += p.foreign;
}

}  // namespace

int cutAlongAggregates(const ConvexPolygon& particle, const std::vector<Aggregate>& aggregates,
                       std::span<const std::uint32_t> near, double cellSize, const SliverLimits& slivers,
                       std::vector<ConvexPolygon>* out, std::vector<Phase>* phase,
                       std::vector<std::int32_t>* aggregateIndex, SliverMerges* merges) {
  const std::size_t before = out->size();
  const CellPolygon whole(particle.data(), particle.count);
  const double vertexTolerance = cutVertexTolerance(whole, cellSize);
  const double zeroArea = specimen_tolerance::kZeroArea * cellSize * cellSize;
  std::vector<CellPolygon> mortar{whole};
  std::vector<Piece> pieces;
  for (std::uint32_t k : near) {
    const std::vector<Vec2>& a = aggregates[k].vertices;
    const int m = static_cast<int>(a.size());
    std::vector<CellPolygon> inside, outside;
    for (const CellPolygon& piece : mortar) {
      CellPolygon rest = piece;  // piece n H_0 n ... n H_i-1
      std::vector<CellPolygon> beyond;
      bool meets = true;
      for (int i = 0; i < m && meets; ++i) {
        const Vec2 e = a[static_cast<std::size_t>((i + 1) % m)] - a[static_cast<std::size_t>(i)];
        const Vec2 outward{e.y, -e.x};  // right-hand perpendicular of a CCW edge
        CellPolygon beyondEdge = rest;
        if (!rest.clip(outward, a[static_cast<std::size_t>(i)])) continue;  // rest lies in H_i
        beyondEdge.clip(-1.0 * outward, a[static_cast<std::size_t>(i)]);
        keepIfArea(beyondEdge, vertexTolerance, zeroArea, &beyond);
        rest.removeDegenerateVertices(vertexTolerance);
        meets = rest.size() >= 3 && signedArea(rest.data(), rest.size()) > zeroArea;
      }
      if (meets) {
        inside.push_back(rest);
        outside.insert(outside.end(), beyond.begin(), beyond.end());
      } else {
        outside.push_back(piece);  // the aggregate misses this piece (or only touches it)
      }
    }
    if (!inside.empty()) {
      for (const CellPolygon& p : inside) {
        pieces.push_back({p, signedArea(p.data(), p.size()), Phase::Aggregate, static_cast<std::int32_t>(k)});
      }
      mortar = std::move(outside);
    }
  }
  if (pieces.empty()) {
    out->push_back(particle);
    phase->push_back(Phase::Mortar);
    aggregateIndex->push_back(-1);
    return 1;
  }
  for (const CellPolygon& p : mortar) pieces.push_back({p, signedArea(p.data(), p.size()), Phase::Mortar, -1});
  if (slivers.area > 0.0) absorbSlivers(&pieces, aggregates, slivers, vertexTolerance, merges);

  // Emit per phase and aggregate, in the order of the pieces (the aggregates in `near` order, then
  // the mortar), each group merged back wherever its union is convex.
  std::vector<std::uint8_t> emitted(pieces.size(), 0);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (emitted[k] != 0) continue;
    std::vector<CellPolygon> group;
    for (std::size_t j = k; j < pieces.size(); ++j) {
      if (emitted[j] == 0 && pieces[j].phase == pieces[k].phase && pieces[j].aggregate == pieces[k].aggregate) {
        group.push_back(pieces[j].polygon);
        emitted[j] = 1;
      }
    }
    const int added = mergeAndEmit(group, vertexTolerance, out);
    phase->insert(phase->end(), static_cast<std::size_t>(added), pieces[k].phase);
    aggregateIndex->insert(aggregateIndex->end(), static_cast<std::size_t>(added), pieces[k].aggregate);
  }
  return static_cast<int>(out->size() - before);
}

}  // namespace polycrack

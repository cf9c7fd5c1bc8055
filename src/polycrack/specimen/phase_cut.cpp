#include "polycrack/specimen/phase_cut.hpp"

#include "polycrack/specimen/cell_polygon.hpp"
#include "polycrack/specimen/tolerances.hpp"
#include "polycrack/specimen/trim.hpp"

namespace polycrack {
namespace {

// Keeps the piece when it has area; `pieces` receives it.
void keepIfArea(CellPolygon piece, double vertexTolerance, double zeroArea, std::vector<CellPolygon>* pieces) {
  piece.removeDegenerateVertices(vertexTolerance);
  if (piece.size() >= 3 && signedArea(piece.data(), piece.size()) > zeroArea) pieces->push_back(piece);
}

void emitPhase(const std::vector<CellPolygon>& pieces, double vertexTolerance, Phase piecePhase, std::int32_t aggregate,
               std::vector<ConvexPolygon>* out, std::vector<Phase>* phase, std::vector<std::int32_t>* aggregateIndex) {
  const int added = mergeAndEmit(pieces, vertexTolerance, out);
  phase->insert(phase->end(), static_cast<std::size_t>(added), piecePhase);
  aggregateIndex->insert(aggregateIndex->end(), static_cast<std::size_t>(added), aggregate);
}

}  // namespace

int cutAlongAggregates(const ConvexPolygon& particle, const std::vector<Aggregate>& aggregates,
                       std::span<const std::uint32_t> near, double cellSize, std::vector<ConvexPolygon>* out,
                       std::vector<Phase>* phase, std::vector<std::int32_t>* aggregateIndex) {
  const std::size_t before = out->size();
  const CellPolygon whole(particle.data(), particle.count);
  const double vertexTolerance = cutVertexTolerance(whole, cellSize);
  const double zeroArea = specimen_tolerance::kZeroArea * cellSize * cellSize;
  std::vector<CellPolygon> mortar{whole};
  bool cut = false;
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
      cut = true;
      emitPhase(inside, vertexTolerance, Phase::Aggregate, static_cast<std::int32_t>(k), out, phase, aggregateIndex);
      mortar = std::move(outside);
    }
  }
  if (!cut) {
    out->push_back(particle);
    phase->push_back(Phase::Mortar);
    aggregateIndex->push_back(-1);
    return 1;
  }
  emitPhase(mortar, vertexTolerance, Phase::Mortar, -1, out, phase, aggregateIndex);
  return static_cast<int>(out->size() - before);
}

}  // namespace polycrack

#include "polycrack/contact3d/neighbour_list3d.hpp"

#include <algorithm>
#include <cmath>

#include "polycrack/core/assert.hpp"

namespace polycrack {

bool neighbourList3DIsStale(const NeighbourList3D& list, const Vec3* position, std::size_t count) {
  if (!list.valid || list.referencePosition.size() != count) return true;
  const double limit = 0.25 * list.skin * list.skin;  // (skin / 2)^2
  for (std::size_t i = 0; i < count; ++i) {
    if (lengthSquared(position[i] - list.referencePosition[i]) > limit) return true;
  }
  return false;
}

void buildNeighbourList3D(const Vec3* position, const double* boundingRadius, std::size_t count, double skin,
                          NeighbourList3D* list) {
  POLYCRACK_ASSERT(skin > 0.0, "the neighbour list needs a positive skin");
  NeighbourList3D& l = *list;
  l.previousPairs.swap(l.pairs);
  l.previousMemory.swap(l.memory);
  l.pairs.clear();
  l.memory.clear();
  l.skin = skin;
  l.referencePosition.assign(position, position + count);
  l.firstStart.assign(count + 1, 0);
  l.secondStart.assign(count + 1, 0);
  l.asSecond.clear();
  ++l.builds;
  l.valid = true;
  if (count == 0) return;

  // linked cells of side h >= 2 R_max + skin over the centroids' box
  double largest = 0.0;
  Vec3 lo = position[0], hi = position[0];
  for (std::size_t i = 0; i < count; ++i) {
    largest = std::max(largest, boundingRadius[i]);
    lo = {std::min(lo.x, position[i].x), std::min(lo.y, position[i].y), std::min(lo.z, position[i].z)};
    hi = {std::max(hi.x, position[i].x), std::max(hi.y, position[i].y), std::max(hi.z, position[i].z)};
  }
  double h = 2.0 * largest + skin;
  const Vec3 extent = hi - lo;
  auto cellsAlong = [&](double e) { return static_cast<std::size_t>(e / h) + 1; };
  auto cellsIn = [&]() { return (extent.x / h + 1.0) * (extent.y / h + 1.0) * (extent.z / h + 1.0); };
  while (cellsIn() > 8.0 * static_cast<double>(count) + 27.0) h *= 2.0;
  const std::size_t nx = cellsAlong(extent.x), ny = cellsAlong(extent.y), nz = cellsAlong(extent.z);
  const std::size_t cellCount = nx * ny * nz;
  auto cellIndex = [&](std::size_t cx, std::size_t cy, std::size_t cz) { return (cz * ny + cy) * nx + cx; };
  auto coordinate = [&](double x, double origin, std::size_t n) {
    return std::min(static_cast<std::size_t>((x - origin) / h), n - 1);
  };
  // counting sort of the particles by cell, in increasing index within a cell
  l.cellStart.assign(cellCount + 1, 0);
  l.cellOf.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t c = cellIndex(coordinate(position[i].x, lo.x, nx), coordinate(position[i].y, lo.y, ny),
                                    coordinate(position[i].z, lo.z, nz));
    l.cellOf[i] = static_cast<std::uint32_t>(c);
    ++l.cellStart[c + 1];
  }
  for (std::size_t c = 0; c < cellCount; ++c) l.cellStart[c + 1] += l.cellStart[c];
  l.cellParticle.resize(count);
  {
    std::vector<std::uint32_t>& fill = l.asSecond;  // scratch for the fill pointers
    fill.assign(l.cellStart.begin(), l.cellStart.end() - 1);
    for (std::size_t i = 0; i < count; ++i)
      l.cellParticle[fill[l.cellOf[i]]++] = static_cast<std::uint32_t>(i);
    fill.clear();
  }

  // each particle against the later particles of its cell and the 26 around it
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t c = l.cellOf[i];
    const std::size_t cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
    const std::size_t begin = l.pairs.size();
    for (std::size_t z = cz == 0 ? 0 : cz - 1; z <= std::min(cz + 1, nz - 1); ++z) {
      for (std::size_t y = cy == 0 ? 0 : cy - 1; y <= std::min(cy + 1, ny - 1); ++y) {
        for (std::size_t x = cx == 0 ? 0 : cx - 1; x <= std::min(cx + 1, nx - 1); ++x) {
          const std::size_t n = cellIndex(x, y, z);
          for (std::uint32_t k = l.cellStart[n]; k < l.cellStart[n + 1]; ++k) {
            const std::uint32_t j = l.cellParticle[k];
            if (j <= i) continue;
            const double reach = boundingRadius[i] + boundingRadius[j] + skin;
            if (lengthSquared(position[j] - position[i]) < reach * reach) {
              l.pairs.push_back({static_cast<std::uint32_t>(i), j});
            }
          }
        }
      }
    }
    std::sort(l.pairs.begin() + static_cast<std::ptrdiff_t>(begin), l.pairs.end(),
              [](NeighbourPair3D a, NeighbourPair3D b) { return a.second < b.second; });
    l.firstStart[i + 1] = static_cast<std::uint32_t>(l.pairs.size());
  }

  // the memory carried over from the old list (both sorted by (first, second))
  l.memory.resize(l.pairs.size());
  std::size_t old = 0;
  for (std::size_t k = 0; k < l.pairs.size(); ++k) {
    const NeighbourPair3D p = l.pairs[k];
    auto before = [](NeighbourPair3D a, NeighbourPair3D b) {
      return a.first < b.first || (a.first == b.first && a.second < b.second);
    };
    while (old < l.previousPairs.size() && before(l.previousPairs[old], p)) ++old;
    l.memory[k] =
        old < l.previousPairs.size() && l.previousPairs[old] == p ? l.previousMemory[old] : PairMemory3D{};
  }

  // incidence by second particle, in increasing pair order
  for (const NeighbourPair3D& p : l.pairs) ++l.secondStart[p.second + 1];
  for (std::size_t i = 0; i < count; ++i) l.secondStart[i + 1] += l.secondStart[i];
  l.asSecond.resize(l.pairs.size());
  l.cellOf.assign(l.secondStart.begin(), l.secondStart.end() - 1);  // fill pointers
  for (std::size_t k = 0; k < l.pairs.size(); ++k) {
    l.asSecond[l.cellOf[l.pairs[k].second]++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace polycrack

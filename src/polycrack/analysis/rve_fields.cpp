#include "polycrack/analysis/rve_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/core/parallel.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The grid never has more cells per axis than this (fragments far apart make cells larger,
// which stays exact: only the number of particles scanned per RVE grows).
constexpr int kMaxCellsPerAxis = 2048;

// Squared distance from c to the segment [a, b].
double segmentDistanceSquared(Vec2 c, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double ee = lengthSquared(e);
  const double t = ee > 0.0 ? std::clamp(dot(c - a, e) / ee, 0.0, 1.0) : 0.0;
  return lengthSquared(c - (a + t * e));
}

// Even-odd rule: true when x lies inside the simple polygon (either orientation).
bool insidePolygon(std::span<const Vec2> polygon, Vec2 x) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > x.y) != (b.y > x.y) && x.x < a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

// True when the circle |y - c| = r passes through the convex CCW polygon: some vertex lies
// farther than r from c and some point of the polygon nearer than r.
bool circlePassesThrough(PolygonView polygon, Vec2 c, double r2) {
  bool farVertex = false;
  for (int v = 0; v < polygon.count && !farVertex; ++v) farVertex = lengthSquared(polygon[v] - c) > r2;
  if (!farVertex) return false;
  bool containsCentre = true;
  for (int v = 0; v < polygon.count; ++v) {
    const Vec2 a = polygon[v], b = polygon[(v + 1) % polygon.count];
    if (cross(b - a, c - a) < 0.0) { containsCentre = false; break; }
  }
  if (containsCentre) return true;
  for (int v = 0; v < polygon.count; ++v) {
    if (segmentDistanceSquared(c, polygon[v], polygon[(v + 1) % polygon.count]) < r2) return true;
  }
  return false;
}

// Fraction t in [0, 1] of the segment from x1 to x2 where it leaves the convex CCW polygon that
// contains x1: t = min over edges (a, b) with n . d > 0 of n . (a - x1) / n . d, n = outward
// normal of the edge, d = x2 - x1 (ray against half-planes).
double exitFraction(const ConvexPolygon& polygon, Vec2 x1, Vec2 x2) {
  const Vec2 d = x2 - x1;
  double t = 1.0;
  for (int v = 0; v < polygon.count; ++v) {
    const Vec2 a = polygon[v], b = polygon[(v + 1) % polygon.count];
    const Vec2 n{b.y - a.y, a.x - b.x};
    const double nd = dot(n, d);
    if (nd > 0.0) t = std::min(t, dot(n, a - x1) / nd);
  }
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace

double rveRadius(const SimulationParameters& parameters) {
  return parameters.analysis.rveRadius > 0.0 ? parameters.analysis.rveRadius
                                             : kDefaultRveRadiusInParticleSizes * parameters.specimen.particleSize;
}

std::size_t RveFields::valueCount() const {
  return static_cast<std::size_t>(std::count(status.begin(), status.end(), static_cast<std::uint8_t>(RveStatus::Valid)));
}

void RveFields::resize(std::size_t particles) {
  for (std::vector<double>* v : {&stressXx, &stressYy, &stressXy, &strainXx, &strainYy, &strainXy, &setArea}) {
    v->resize(particles);
  }
  status.resize(particles);
}

RveAnalysis::RveAnalysis(const System& s, std::span<const Vec2> outline, double radius) : radius_(radius) {
  POLYCRACK_ASSERT(radius > 0.0, "the RVE radius must be positive");
  POLYCRACK_ASSERT(outline.size() >= 3, "the outline needs three vertices");
  const std::uint32_t n = s.particleCount();
  const double r2 = radius * radius;
  insideSpecimen_.assign(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec2 x = s.initialPosition[i];
    bool fits = insidePolygon(outline, x);
    for (std::size_t e = 0; e < outline.size() && fits; ++e) {
      fits = segmentDistanceSquared(x, outline[e], outline[(e + 1) % outline.size()]) >= r2;
    }
    insideSpecimen_[i] = fits ? 1 : 0;
    largestBoundingRadius_ = std::max(largestBoundingRadius_, s.boundingRadius[i]);
  }
  // Bond cut points from the initial polygons (angle 0: the shape as generated).
  const BondArrays& b = s.bonds;
  bondCutFraction_.resize(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t i = b.first[k], j = b.second[k];
    ConvexPolygon initial;
    placeShape(s.shape[i], s.initialPosition[i], Rotation{}, &initial);
    bondCutFraction_[k] = exitFraction(initial, s.initialPosition[i], s.initialPosition[j]);
  }
  scratch_.resize(static_cast<std::size_t>(s.threadCount));
  for (ThreadScratch& t : scratch_) t.boundary.reserve(256);
}

std::size_t RveAnalysis::insideSpecimenCount() const {
  return static_cast<std::size_t>(std::count(insideSpecimen_.begin(), insideSpecimen_.end(), std::uint8_t{1}));
}

// Counting sort of the current centroids into square cells of edge >= (r + R_max) / 2 covering
// their bounding box.
void RveAnalysis::buildGrid(const System& s) {
  const std::uint32_t n = s.particleCount();
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, hi = -lo;
  for (const Vec2& x : s.position) {
    if (!std::isfinite(x.x) || !std::isfinite(x.y)) continue;
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y)};
  }
  if (!(lo.x <= hi.x)) lo = hi = Vec2{};  // no finite position
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  cellSize_ = std::max(0.5 * (radius_ + largestBoundingRadius_), extent / (kMaxCellsPerAxis - 1));
  gridOrigin_ = lo;
  columns_ = static_cast<int>(std::floor((hi.x - lo.x) / cellSize_)) + 1;
  rows_ = static_cast<int>(std::floor((hi.y - lo.y) / cellSize_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cellStart_.assign(cells + 1, 0);
  cellOfParticle_.resize(n);
  particlesByCell_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    // A non-finite position (never after a stable step) goes to cell 0, where no distance test
    // accepts it.
    const Vec2 x = s.position[i];
    const bool finite = std::isfinite(x.x) && std::isfinite(x.y);
    const int cx = finite ? std::min(static_cast<int>((x.x - lo.x) / cellSize_), columns_ - 1) : 0;
    const int cy = finite ? std::min(static_cast<int>((x.y - lo.y) / cellSize_), rows_ - 1) : 0;
    cellOfParticle_[i] = static_cast<std::uint32_t>(cy * columns_ + cx);
    ++cellStart_[cellOfParticle_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  fillCursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::uint32_t i = 0; i < n; ++i) particlesByCell_[fillCursor_[cellOfParticle_[i]]++] = i;
}

// Every force on each particle, grouped by particle (CSR), in a fixed order: particle contacts
// in slot order, platen contacts in slot order, intact bonds in bond order.
void RveAnalysis::buildInteractions(const System& s) {
  const std::uint32_t n = s.particleCount();
  const std::vector<ContactSlot>& pairs = s.workspace().contacts.particlePairs;
  const std::vector<ContactSlot>& bodyPairs = s.workspace().contacts.bodyPairs;
  const BondArrays& b = s.bonds;
  POLYCRACK_ASSERT(pairs.size() == s.workspace().candidates.size() && bodyPairs.size() == s.workspace().contacts.bodyCandidates.size(),
                   "contact slots must belong to the current candidates");
  interactionStart_.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs[k].active) continue;
    ++interactionStart_[s.workspace().candidates.first[k] + 1];
    ++interactionStart_[s.workspace().candidates.second[k] + 1];
  }
  for (std::size_t k = 0; k < bodyPairs.size(); ++k) {
    if (bodyPairs[k].active) ++interactionStart_[s.workspace().contacts.bodyCandidates.particle[k] + 1];
  }
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    ++interactionStart_[b.first[k] + 1];
    ++interactionStart_[b.second[k] + 1];
  }
  for (std::uint32_t i = 0; i < n; ++i) interactionStart_[i + 1] += interactionStart_[i];
  interactions_.resize(interactionStart_[n]);
  fillCursor_.assign(interactionStart_.begin(), interactionStart_.end() - 1);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ContactSlot& c = pairs[k];
    if (!c.active) continue;
    const std::uint32_t i = s.workspace().candidates.first[k], j = s.workspace().candidates.second[k];
    interactions_[fillCursor_[j]++] = {c.point, c.force, i};
    interactions_[fillCursor_[i]++] = {c.point, -c.force, j};
  }
  for (std::size_t k = 0; k < bodyPairs.size(); ++k) {
    const ContactSlot& c = bodyPairs[k];
    if (!c.active) continue;
    const std::uint32_t i = s.workspace().contacts.bodyCandidates.particle[k];
    interactions_[fillCursor_[i]++] = {c.point, c.force, kRigBody};
  }
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const std::uint32_t i = b.first[k], j = b.second[k];
    const Vec2 cut = s.position[i] + bondCutFraction_[k] * (s.position[j] - s.position[i]);
    interactions_[fillCursor_[i]++] = {cut, b.forceOnFirst[k], j};
    interactions_[fillCursor_[j]++] = {cut, -b.forceOnFirst[k], i};
  }
}

void RveAnalysis::evaluate(const System& s, RveFields* out) {
  const std::uint32_t n = s.particleCount();
  POLYCRACK_ASSERT(n == insideSpecimen_.size(), "the RVE analysis belongs to another System");
  POLYCRACK_ASSERT(s.worldPolygon.size() == n, "world polygons missing");
  out->resize(n);
  if (n == 0) return;
  buildGrid(s);
  buildInteractions(s);
  const std::size_t threads = static_cast<std::size_t>(s.threadCount);
  if (scratch_.size() < threads) scratch_.resize(threads);  // allocates when the team grows
  const std::int64_t count = n;
#pragma omp parallel if (count >= parallelMinimumItems()) num_threads(s.threadCount)
  {
    ThreadScratch& scratch = scratch_[static_cast<std::size_t>(threadNumber())];
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t pp = 0; pp < count; ++pp) evaluateParticle(s, static_cast<std::uint32_t>(pp), scratch, out);
  }
}

// One particle's RVE; writes only entry p of `out`.
void RveAnalysis::evaluateParticle(const System& s, std::uint32_t p, ThreadScratch& scratch, RveFields* out) const {
  const auto markNone = [&](RveStatus status) {
    out->stressXx[p] = out->stressYy[p] = out->stressXy[p] = kNaN;
    out->strainXx[p] = out->strainYy[p] = out->strainXy[p] = kNaN;
    out->setArea[p] = kNaN;
    out->status[p] = static_cast<std::uint8_t>(status);
  };
  if (!insideSpecimen_[p]) return markNone(RveStatus::OutsideSpecimen);

  const Vec2 c = s.position[p];
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return markNone(RveStatus::OpenBoundary);
  const Vec2 origin = s.initialPosition[p];
  const double r2 = radius_ * radius_;
  const double reach = radius_ + largestBoundingRadius_;
  const int cx0 = std::max(static_cast<int>(std::floor((c.x - reach - gridOrigin_.x) / cellSize_)), 0);
  const int cx1 = std::min(static_cast<int>(std::floor((c.x + reach - gridOrigin_.x) / cellSize_)), columns_ - 1);
  const int cy0 = std::max(static_cast<int>(std::floor((c.y - reach - gridOrigin_.y) / cellSize_)), 0);
  const int cy1 = std::min(static_cast<int>(std::floor((c.y + reach - gridOrigin_.y) / cellSize_)), rows_ - 1);

  // Stress sum T_ij = sum (x - c)_i f_j, the set's area, and the boundary particles.
  double txx = 0.0, txy = 0.0, tyx = 0.0, tyy = 0.0, setArea = 0.0;
  std::vector<BoundaryEntry>& boundary = scratch.boundary;
  boundary.clear();
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const std::size_t cell = static_cast<std::size_t>(cy) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(cx);
      for (std::uint32_t slot = cellStart_[cell]; slot < cellStart_[cell + 1]; ++slot) {
        const std::uint32_t q = particlesByCell_[slot];
        const double d2 = lengthSquared(s.position[q] - c);
        // Member of the set S: the forces from outside S on q.
        if (d2 < r2) {
          setArea += s.shape[q].area;
          for (std::uint32_t e = interactionStart_[q]; e < interactionStart_[q + 1]; ++e) {
            const Interaction& f = interactions_[e];
            if (f.other != kRigBody && lengthSquared(s.position[f.other] - c) < r2) continue;  // inside S
            const Vec2 y = f.point - c;
            txx += y.x * f.force.x;
            txy += y.x * f.force.y;
            tyx += y.y * f.force.x;
            tyy += y.y * f.force.y;
          }
        }
        // Boundary particle a: the circle passes through its polygon.
        if (q == p) continue;
        const double br = s.boundingRadius[q];
        const double inner = radius_ - br;
        if (d2 > (radius_ + br) * (radius_ + br) || (inner > 0.0 && d2 < inner * inner)) continue;
        if (!circlePassesThrough(s.worldPolygon[q], c, r2)) continue;
        const Vec2 y = s.initialPosition[q] - origin;
        boundary.push_back({std::atan2(y.y, y.x), q});
      }
    }
  }

  // Boundary polygon in angular order; it must close around p (every angular gap below pi).
  if (boundary.size() < 3) return markNone(RveStatus::OpenBoundary);
  std::sort(boundary.begin(), boundary.end(), [](const BoundaryEntry& a, const BoundaryEntry& b) {
    return a.angle < b.angle || (a.angle == b.angle && a.particle < b.particle);
  });
  double largestGap = boundary.front().angle + 2.0 * M_PI - boundary.back().angle;
  for (std::size_t k = 1; k < boundary.size(); ++k) {
    largestGap = std::max(largestGap, boundary[k].angle - boundary[k - 1].angle);
  }
  if (largestGap >= M_PI) return markNone(RveStatus::OpenBoundary);

  // Strain, eq. 6: S_ij = sum_e u_e,i (n l)_e,j over the edges of the initial polygon.
  double area2 = 0.0, sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0;
  const std::size_t m = boundary.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t a = boundary[k].particle, b = boundary[(k + 1) % m].particle;
    const Vec2 ya = s.initialPosition[a] - origin, yb = s.initialPosition[b] - origin;
    const Vec2 ua = s.position[a] - s.initialPosition[a], ub = s.position[b] - s.initialPosition[b];
    const Vec2 u = 0.5 * (ua + ub);
    const Vec2 nl{yb.y - ya.y, ya.x - yb.x};  // outward normal * edge length (CCW)
    area2 += cross(ya, yb);
    sxx += u.x * nl.x;
    sxy += u.x * nl.y;
    syx += u.y * nl.x;
    syy += u.y * nl.y;
  }
  if (!(area2 > 0.0)) return markNone(RveStatus::OpenBoundary);
  const double area = 0.5 * area2;
  out->strainXx[p] = sxx / area;
  out->strainYy[p] = syy / area;
  out->strainXy[p] = (sxy + syx) / (2.0 * area);

  // Stress, eq. 5: symmetrised, over V = A_S d.
  const double volume = setArea * s.thickness;
  out->stressXx[p] = txx / volume;
  out->stressYy[p] = tyy / volume;
  out->stressXy[p] = (txy + tyx) / (2.0 * volume);
  out->setArea[p] = setArea;
  out->status[p] = static_cast<std::uint8_t>(RveStatus::Valid);
}

std::vector<std::uint32_t> centralParticles(const System& s, Vec2 lo, Vec2 hi, double fraction) {
  const Vec2 middle = 0.5 * (lo + hi);
  const Vec2 half = (0.5 * fraction) * (hi - lo);
  std::vector<std::uint32_t> particles;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    const Vec2 x = s.initialPosition[i];
    if (std::abs(x.x - middle.x) <= half.x && std::abs(x.y - middle.y) <= half.y) particles.push_back(i);
  }
  return particles;
}

double rveStrainRatio(const RveFields& fields, std::span<const std::uint32_t> particles) {
  double xx = 0.0, yy = 0.0;
  std::size_t count = 0;
  for (std::uint32_t i : particles) {
    if (!fields.hasValue(i)) continue;
    xx += fields.strainXx[i];
    yy += fields.strainYy[i];
    ++count;
  }
  if (count == 0) return kNaN;
  return yy != 0.0 ? -xx / yy : 0.0;
}

}  // namespace polycrack

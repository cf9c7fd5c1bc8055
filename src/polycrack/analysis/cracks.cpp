#include "polycrack/analysis/cracks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace polycrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegree = 180.0 / M_PI;

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t root(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  // Joins the sets of a and b; returns the new root (the smaller index).
  std::uint32_t join(std::uint32_t a, std::uint32_t b) {
    a = root(a);
    b = root(b);
    if (a == b) return a;
    parent[std::max(a, b)] = std::min(a, b);
    return std::min(a, b);
  }
};

// Pairs (f, g), f < g, of faces with a reference end point in common (within `tolerance` [m]).
std::vector<std::pair<std::uint32_t, std::uint32_t>> touchingFaces(const std::vector<CrackFace>& faces,
                                                                   double tolerance) {
  struct EndPoint {
    Vec2 p;
    std::uint32_t face;
  };
  std::vector<EndPoint> points;
  points.reserve(2 * faces.size());
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    points.push_back({faces[f].referenceStart, f});
    points.push_back({faces[f].referenceEnd, f});
  }
  std::sort(points.begin(), points.end(), [](const EndPoint& a, const EndPoint& b) {
    return a.p.x < b.p.x || (a.p.x == b.p.x && a.face < b.face);
  });
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const double tolerance2 = tolerance * tolerance;
  for (std::size_t a = 0; a < points.size(); ++a) {
    for (std::size_t b = a + 1; b < points.size() && points[b].p.x - points[a].p.x <= tolerance; ++b) {
      if (points[a].face == points[b].face || lengthSquared(points[b].p - points[a].p) > tolerance2) continue;
      pairs.emplace_back(std::min(points[a].face, points[b].face), std::max(points[a].face, points[b].face));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// The order faces broke in: birth step, then bond; faces without a record last.
bool brokeBefore(const CrackFace& a, const CrackFace& b) {
  const std::int64_t sa = a.birthStep < 0 ? std::numeric_limits<std::int64_t>::max() : a.birthStep;
  const std::int64_t sb = b.birthStep < 0 ? std::numeric_limits<std::int64_t>::max() : b.birthStep;
  return sa < sb || (sa == sb && a.bond < b.bond);
}

double loadFraction(double load, double peakLoad) { return peakLoad > 0.0 ? load / peakLoad : kNaN; }

// Doubled-angle sums C = sum w cos 2 phi, S = sum w sin 2 phi and W = sum w of a face's direction
// t against the axis a, with w = |t|: cos 2 phi = (c^2 - s^2) / |t|^2, sin 2 phi = 2 c s / |t|^2,
// c = a . t, s = a x t.
struct AxialSums {
  double c = 0.0, s = 0.0, w = 0.0;
  void add(Vec2 t, Vec2 axis) {
    const double l = length(t);
    if (l == 0.0) return;
    const double ct = dot(axis, t), st = cross(axis, t);
    c += (ct * ct - st * st) / l;
    s += 2.0 * ct * st / l;
    w += l;
  }
  double inclinationDeg() const { return 0.5 * std::atan2(s, c) * kDegree; }
  double coherence() const { return w > 0.0 ? std::hypot(c, s) / w : 0.0; }
};

// The trend and elongation of step 3 of findCracks, about the reference point o (a point of the
// crack, against cancellation).
struct SecondMoment {
  double l = 0.0, u = 0.0, w = 0.0, uu = 0.0, uw = 0.0, ww = 0.0;
  void add(Vec2 p, Vec2 q, Vec2 axis, Vec2 o) {
    const double length = polycrack::length(q - p);
    const double pu = dot(axis, p - o), pw = cross(axis, p - o), qu = dot(axis, q - o), qw = cross(axis, q - o);
    l += length;
    u += length * 0.5 * (pu + qu);
    w += length * 0.5 * (pw + qw);
    uu += length * ((pu * pu + qu * qu) / 3.0 + pu * qu / 3.0);
    ww += length * ((pw * pw + qw * qw) / 3.0 + pw * qw / 3.0);
    uw += length * ((pu * pw + qu * qw) / 3.0 + (pu * qw + qu * pw) / 6.0);
  }
  void result(double* trendDeg, double* elongation) const {
    if (l <= 0.0) {
      *trendDeg = 0.0;
      *elongation = 0.0;
      return;
    }
    const double cu = u / l, cw = w / l;
    const double cuu = uu / l - cu * cu, cww = ww / l - cw * cw, cuw = uw / l - cu * cw;
    *trendDeg = 0.5 * std::atan2(2.0 * cuw, cuu - cww) * kDegree;
    const double mean = 0.5 * (cuu + cww), radius = std::hypot(0.5 * (cuu - cww), cuw);
    *elongation = mean + radius > 0.0 ? 1.0 - std::max(0.0, mean - radius) / (mean + radius) : 0.0;
  }
};

void measure(const std::vector<CrackFace>& faces, const CrackOptions& options, Crack* crack) {
  const Vec2 axis = options.loadingAxis;
  AxialSums sums;
  SecondMoment moment;
  const Vec2 origin = faces[crack->faces.front()].start;
  double weightedOpening = 0.0, weightedSliding = 0.0;
  double alongMin = INFINITY, alongMax = -INFINITY, acrossMin = INFINITY, acrossMax = -INFINITY;
  crack->boxMin = {INFINITY, INFINITY};
  crack->boxMax = {-INFINITY, -INFINITY};
  crack->maxOpening = -INFINITY;
  std::vector<Vec2> ends;
  ends.reserve(2 * crack->faces.size());
  for (std::uint32_t f : crack->faces) {
    const CrackFace& face = faces[f];
    const double l = face.length();
    crack->length += l;
    sums.add(face.end - face.start, axis);
    moment.add(face.start, face.end, axis, origin);
    weightedOpening += l * face.opening;
    weightedSliding += l * std::abs(face.sliding);
    crack->maxOpening = std::max(crack->maxOpening, face.opening);
    for (Vec2 p : {face.start, face.end}) {
      ends.push_back(p);
      crack->boxMin = {std::min(crack->boxMin.x, p.x), std::min(crack->boxMin.y, p.y)};
      crack->boxMax = {std::max(crack->boxMax.x, p.x), std::max(crack->boxMax.y, p.y)};
      alongMin = std::min(alongMin, dot(axis, p));
      alongMax = std::max(alongMax, dot(axis, p));
      acrossMin = std::min(acrossMin, cross(axis, p));
      acrossMax = std::max(acrossMax, cross(axis, p));
    }
  }
  double extent2 = 0.0;
  for (std::size_t a = 0; a < ends.size(); ++a) {
    for (std::size_t b = a + 1; b < ends.size(); ++b) extent2 = std::max(extent2, lengthSquared(ends[b] - ends[a]));
  }
  crack->extent = std::sqrt(extent2);
  crack->tortuosity = crack->extent > 0.0 ? crack->length / crack->extent : kNaN;
  crack->inclinationDeg = sums.inclinationDeg();
  crack->orientationDeg = std::abs(crack->inclinationDeg);
  crack->orientationCoherence = sums.coherence();
  moment.result(&crack->trendDeg, &crack->elongation);
  crack->spanAlongLoad = alongMax - alongMin;
  crack->spanAcrossLoad = acrossMax - acrossMin;
  crack->meanOpening = crack->length > 0.0 ? weightedOpening / crack->length : 0.0;
  crack->meanSliding = crack->length > 0.0 ? weightedSliding / crack->length : 0.0;
  const CrackFace& first = faces[crack->faces.front()];
  crack->birthTime = first.birthTime;
  crack->birthLoadFraction = loadFraction(first.birthLoad, options.peakLoad);
  crack->largestFirstTime = kNaN;
  crack->largestFirstLoadFraction = kNaN;
  crack->largestSinceTime = kNaN;
}

// Step 4 of findCracks: replays the breaks and records when each crack (a part of it) led.
void replayLargest(const std::vector<CrackFace>& faces, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& touching,
                   const CrackOptions& options, CrackPattern* pattern) {
  const std::size_t n = faces.size();
  std::vector<std::uint32_t> neighbourStart(n + 1, 0), neighbours(2 * touching.size());
  for (const auto& [f, g] : touching) {
    ++neighbourStart[f + 1];
    ++neighbourStart[g + 1];
  }
  for (std::size_t f = 0; f < n; ++f) neighbourStart[f + 1] += neighbourStart[f];
  std::vector<std::uint32_t> fill(neighbourStart.begin(), neighbourStart.end() - 1);
  for (const auto& [f, g] : touching) {
    neighbours[fill[f]++] = g;
    neighbours[fill[g]++] = f;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return brokeBefore(faces[a], faces[b]); });

  UnionFind components(n);
  std::vector<double> componentLength(n, 0.0);  // at the root [m]
  std::vector<std::uint8_t> active(n, 0);
  std::uint32_t leaderFace = 0;  // a face of the largest component so far
  double leaderLength = -1.0;
  std::uint32_t leaderCrack = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t k = 0; k < n && faces[order[k]].birthStep >= 0;) {
    const std::int64_t step = faces[order[k]].birthStep;
    const std::size_t groupBegin = k;
    for (; k < n && faces[order[k]].birthStep == step; ++k) {
      const std::uint32_t f = order[k];
      active[f] = 1;
      componentLength[f] = faces[f].referenceLength;
      for (std::uint32_t e = neighbourStart[f]; e < neighbourStart[f + 1]; ++e) {
        const std::uint32_t g = neighbours[e];
        if (!active[g]) continue;
        const std::uint32_t a = components.root(f), b = components.root(g);
        if (a == b) continue;
        const double joined = componentLength[a] + componentLength[b];
        componentLength[components.join(a, b)] = joined;
      }
    }
    // The leader keeps its title unless a component of this step is strictly longer.
    if (leaderLength >= 0.0) leaderLength = componentLength[components.root(leaderFace)];
    for (std::size_t g = groupBegin; g < k; ++g) {
      const double l = componentLength[components.root(order[g])];
      if (l > leaderLength) {
        leaderLength = l;
        leaderFace = order[g];
      }
    }
    const std::uint32_t crack = pattern->crackOfFace[leaderFace];
    if (crack != leaderCrack) {
      Crack& c = pattern->cracks[crack];
      const CrackFace& at = faces[order[groupBegin]];
      if (std::isnan(c.largestFirstTime)) {
        c.largestFirstTime = at.birthTime;
        c.largestFirstLoadFraction = loadFraction(at.birthLoad, options.peakLoad);
      }
      c.largestSinceTime = at.birthTime;
      leaderCrack = crack;
    }
  }
}

}  // namespace

CrackPattern findCracks(const std::vector<CrackFace>& faces, const CrackOptions& options) {
  CrackPattern pattern;
  const std::size_t n = faces.size();
  pattern.crackOfFace.assign(n, 0);
  if (n == 0) return pattern;
  const auto touching = touchingFaces(faces, kCrackJoinTolerance * options.particleSize);
  UnionFind sets(n);
  for (const auto& [f, g] : touching) sets.join(f, g);

  // The earliest face of each set (its root's entry), then the sets in that order.
  std::vector<std::uint32_t> earliest(n, std::numeric_limits<std::uint32_t>::max());
  for (std::uint32_t f = 0; f < n; ++f) {
    std::uint32_t& e = earliest[sets.root(f)];
    if (e == std::numeric_limits<std::uint32_t>::max() || brokeBefore(faces[f], faces[e])) e = f;
  }
  std::vector<std::uint32_t> roots;
  for (std::uint32_t f = 0; f < n; ++f) {
    if (sets.root(f) == f) roots.push_back(f);
  }
  std::sort(roots.begin(), roots.end(),
            [&](std::uint32_t a, std::uint32_t b) { return brokeBefore(faces[earliest[a]], faces[earliest[b]]); });
  std::vector<std::uint32_t> idOfRoot(n, 0);
  pattern.cracks.resize(roots.size());
  for (std::uint32_t id = 0; id < roots.size(); ++id) {
    idOfRoot[roots[id]] = id;
    pattern.cracks[id].id = id;
  }
  for (std::uint32_t f = 0; f < n; ++f) {
    const std::uint32_t id = idOfRoot[sets.root(f)];
    pattern.crackOfFace[f] = id;
    pattern.cracks[id].faces.push_back(f);
  }
  for (Crack& crack : pattern.cracks) {
    // The earliest face first, for the birth; the rest in increasing index.
    const std::uint32_t e = earliest[sets.root(crack.faces.front())];
    std::iter_swap(crack.faces.begin(), std::find(crack.faces.begin(), crack.faces.end(), e));
    measure(faces, options, &crack);
    std::sort(crack.faces.begin(), crack.faces.end());
  }
  for (const Crack& crack : pattern.cracks) {
    if (crack.length > pattern.cracks[pattern.largest].length) pattern.largest = crack.id;
  }
  replayLargest(faces, touching, options, &pattern);
  return pattern;
}

double meanFaceOrientationDeg(const std::vector<CrackFace>& faces, Vec2 loadingAxis) {
  if (faces.empty()) return kNaN;
  AxialSums sums;
  for (const CrackFace& f : faces) sums.add(f.end - f.start, loadingAxis);
  return std::abs(sums.inclinationDeg());
}

}  // namespace polycrack

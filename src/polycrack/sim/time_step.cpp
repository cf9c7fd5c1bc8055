#include "polycrack/sim/time_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "polycrack/force/bond_kinds.hpp"
#include "polycrack/force/contact_kinds.hpp"
#include "polycrack/force/element_matrix.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/specimen/tolerances.hpp"

namespace polycrack {
namespace {

// Particle i's three rows of K (or of C): the 3 x 3 diagonal block, summed with signs (terms of
// different elements cancel there as they do in K), and per row the sum of |K_rc| over the
// columns of the other particles.
struct RowBlock {
  double diagonal[3][3] = {};
  double offDiagonal[3] = {};
};

// Gershgorin's bound of row r: K_rr + sum_{c != r} |K_rc|.
double rowBound(const RowBlock& b, int r) {
  double sum = b.diagonal[r][r] + b.offDiagonal[r];
  for (int c = 0; c < 3; ++c) sum += c == r ? 0.0 : std::abs(b.diagonal[r][c]);
  return sum;
}

// Distributes a two-particle element over the row blocks: its diagonal blocks to i's and j's,
// |its off-diagonal blocks| to the off-diagonal sums. A null block is a particle whose motion
// is prescribed (kinematic): it has no rows, and its columns drop out of the other's (they are
// no degrees of freedom).
void addElement(const ElementMatrix& k, RowBlock* i, RowBlock* j) {
  RowBlock* blocks[2] = {i, j};
  for (int side = 0; side < 2; ++side) {
    RowBlock* own = blocks[side];
    if (own == nullptr) continue;
    const bool coupled = blocks[1 - side] != nullptr;
    const int o = 3 * side, p = 3 - o;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        own->diagonal[r][c] += k[o + r][o + c];
        if (coupled) own->offDiagonal[r] += std::abs(k[o + r][p + c]);
      }
    }
  }
}

// One side of a contact force along the unit vector u at the point x of particle i:
// (u_x, u_y, cross(x - x_i, u) / rho_i), the particle's generalised direction (sign: the force
// on j along +u, on i along -u).
std::array<double, 3> sideOf(const System& s, std::uint32_t i, const std::vector<double>& rho, Vec2 point, Vec2 u) {
  return {u.x, u.y, cross(point - s.position[i], u) / rho[i]};
}

// A contact between i and j along u at `point`: b = (-side_i, side_j).
ElementVector pairDirection(const std::array<double, 3>& sideI, const std::array<double, 3>& sideJ) {
  return {-sideI[0], -sideI[1], -sideI[2], sideJ[0], sideJ[1], sideJ[2]};
}

// Particle i's world polygon in the current configuration.
ConvexPolygon worldPolygonOf(const System& s, std::uint32_t i) {
  const ConvexPolygon& local = s.shape[i].local;
  const Rotation rotation = Rotation::fromAngle(s.angle[i]);
  ConvexPolygon world;
  for (int v = 0; v < local.count; ++v) world.push(s.position[i] + rotation.apply(local[v]));
  return world;
}

// The edge v of a polygon as a two-vertex polygon (for sharedEdgeLength).
ConvexPolygon edgeOf(const ConvexPolygon& p, int v) {
  ConvexPolygon edge;
  edge.push(p[v]);
  edge.push(p[v + 1 == p.count ? 0 : v + 1]);
  return edge;
}

// The stiffness and damping rows of every particle, assembled element by element.
struct RowBlocks {
  std::vector<RowBlock> stiffness;
  std::vector<RowBlock> damping;
  RowBlock* stiffnessOf(const System& s, std::uint32_t i) { return s.inverseMass[i] > 0.0 ? &stiffness[i] : nullptr; }
  RowBlock* dampingOf(const System& s, std::uint32_t i) { return s.inverseMass[i] > 0.0 ? &damping[i] : nullptr; }
};

// Bonds: each kind's stiffness rows (K::addStiffness, force/bond_kind.hpp: the bar's axial
// spring; the beams' frame element, force/frame_bond.hpp) and the axial damper m_red c of every
// kind, in the reference configuration (the current positions).
template <class K>
void addBondsOf(const System& s, const std::vector<double>& rho, RowBlocks* rows) {
  const BondArrays& b = s.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const std::uint32_t i = b.first[k], j = b.second[k];
    const BondFrame frame{normalized(s.position[j] - s.position[i]), rho[i], rho[j]};
    ElementMatrix stiffness{};
    K::addStiffness(b, k, frame, &stiffness);
    addElement(stiffness, rows->stiffnessOf(s, i), rows->stiffnessOf(s, j));
    ElementMatrix damping{};
    addBondDamping(s.bondLaw, b, k, frame, &damping);
    addElement(damping, rows->dampingOf(s, i), rows->dampingOf(s, j));
  }
}

void addBonds(const System& s, const std::vector<double>& rho, RowBlocks* rows) {
  withBondKind(bondKindOf(s.bondLaw), [&](auto kind) { addBondsOf<decltype(kind)>(s, rho, rows); });
}

// A contact kind's rows (force/contact_kind.hpp ContactRows) along the normal n at a point
// between the sides sideI (n) and sideJ: its normal spring along the generalised normal, its
// normal and tangential dampers along the normal and the tangent perp(n). sideJ empty
// (kinematic) rows are dropped by addElement.
void addContact(const ContactRows& t, const ElementVector& normal, const ElementVector& tangent, RowBlock* stiffnessI,
                RowBlock* stiffnessJ, RowBlock* dampingI, RowBlock* dampingJ) {
  ElementMatrix k{}, c{};
  addRankOne(&k, normal, t.normalStiffness);
  addRankOne(&c, normal, t.normalDamper);
  addRankOne(&c, tangent, t.tangentialDamper);
  addElement(k, stiffnessI, stiffnessJ);
  addElement(c, dampingI, dampingJ);
}

// A contact kind's tangential spring against a rigid partner (no rows, no columns) along the
// generalised tangent of particle i.
void addRigidTangentialSpring(const ContactRows& t, const ElementVector& tangent, RowBlock* stiffnessI) {
  ElementMatrix spring{};
  addRankOne(&spring, tangent, t.tangentialSpring);
  addElement(spring, stiffnessI, nullptr);
}

// Contacts: every edge of every particle pressed along its whole length w against what lies
// across it (the compressed lattice, the stiffest contact state; dA/d delta = w for a straight
// contact line, the force at the line's midpoint, docs/model.md section 4):
//   - the part shared with a bonded neighbour j: a particle contact i-j at the midpoint of the
//     shared part, normal the edge's outward normal (ParticleContact::pairRows);
//   - the rest of the edge: a particle contact with a partner like i itself, mirrored lever arms
//     (ParticleContact::freeEdgeRows), which bounds a fragment's of i's size and a platen's normal
//     rows, and the body contact's rows of the same edge (BodyContact::freeEdgeRows: the
//     platens' tangential spring k_s d along the edge, Cundall-Strack).
// The rows' values are the kinds' (force/particle_contact.hpp, force/body_contact.hpp); these
// loops place them.
void addContacts(const System& s, const std::vector<double>& rho, RowBlocks* rows) {
  const std::uint32_t n = s.particleCount();
  std::vector<ConvexPolygon> world(n);
  std::vector<std::uint32_t> edgeStart(n + 1, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    world[i] = worldPolygonOf(s, i);
    edgeStart[i + 1] = edgeStart[i] + static_cast<std::uint32_t>(world[i].count);
  }
  std::vector<double> shared(edgeStart[n], 0.0);  // per edge: the length shared with bonded neighbours
  const BondArrays& b = s.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t i = b.first[k], j = b.second[k];
    const double tolerance = specimen_tolerance::kCollinearEdge * 2.0 * std::max(s.boundingRadius[i], s.boundingRadius[j]);
    for (int v = 0; v < world[i].count; ++v) {
      Vec2 midpoint;
      const double w = sharedEdgeLength(edgeOf(world[i], v), world[j], tolerance, &midpoint);
      if (w == 0.0) continue;
      shared[edgeStart[i] + static_cast<std::uint32_t>(v)] += w;
      const Vec2 edge = world[i][v + 1 == world[i].count ? 0 : v + 1] - world[i][v];
      const Vec2 normal = normalized(Vec2{edge.y, -edge.x});  // outward of a CCW polygon
      const Vec2 tangent = perp(normal);
      addContact(ParticleContact::pairRows(s, i, j, w),
                 pairDirection(sideOf(s, i, rho, midpoint, normal), sideOf(s, j, rho, midpoint, normal)),
                 pairDirection(sideOf(s, i, rho, midpoint, tangent), sideOf(s, j, rho, midpoint, tangent)),
                 rows->stiffnessOf(s, i), rows->stiffnessOf(s, j), rows->dampingOf(s, i), rows->dampingOf(s, j));
    }
    for (int v = 0; v < world[j].count; ++v) {
      shared[edgeStart[j] + static_cast<std::uint32_t>(v)] += sharedEdgeLength(edgeOf(world[j], v), world[i], tolerance);
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.inverseMass[i] == 0.0) continue;
    const ConvexPolygon& p = world[i];
    for (int v = 0; v < p.count; ++v) {
      const Vec2 edge = p[v + 1 == p.count ? 0 : v + 1] - p[v];
      const double free = length(edge) - shared[edgeStart[i] + static_cast<std::uint32_t>(v)];
      if (!(free > 1e-9 * length(edge))) continue;
      const Vec2 normal = normalized(Vec2{edge.y, -edge.x});
      const Vec2 tangent = perp(normal);
      const Vec2 midpoint = p[v] + 0.5 * edge;
      // the mirrored partner: its side is i's side with the sign of a force on j
      const std::array<double, 3> sideN = sideOf(s, i, rho, midpoint, normal);
      const std::array<double, 3> sideT = sideOf(s, i, rho, midpoint, tangent);
      const ElementVector normalDirection{-sideN[0], -sideN[1], -sideN[2], sideN[0], sideN[1], -sideN[2]};
      const ElementVector tangentDirection{-sideT[0], -sideT[1], -sideT[2], sideT[0], sideT[1], -sideT[2]};
      RowBlock mirrorStiffness, mirrorDamping;  // the partner's rows, not kept
      addContact(ParticleContact::freeEdgeRows(s, i, free), normalDirection, tangentDirection, &rows->stiffness[i],
                 &mirrorStiffness, &rows->damping[i], &mirrorDamping);
      // a platen's: the platen is rigid, no partner
      addRigidTangentialSpring(BodyContact::freeEdgeRows(s, i, free), tangentDirection, &rows->stiffness[i]);
    }
  }
}

}  // namespace

std::vector<ParticleFrequencyBound> particleFrequencyBounds(const System& s) {
  const std::uint32_t n = s.particleCount();
  std::vector<double> rho(n);  // radius of gyration sqrt(theta / m) [m]
  for (std::uint32_t i = 0; i < n; ++i) rho[i] = std::sqrt(1.0 / (s.mass[i] * s.inverseInertia[i]));
  RowBlocks rows{std::vector<RowBlock>(n), std::vector<RowBlock>(n)};
  addBonds(s, rho, &rows);
  addContacts(s, rho, &rows);
  std::vector<ParticleFrequencyBound> bounds(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.inverseMass[i] == 0.0) continue;
    double limit = INFINITY;
    for (int r = 0; r < 3; ++r) {
      const ParticleFrequencyBound row{rowBound(rows.stiffness[i], r) / s.mass[i], rowBound(rows.damping[i], r) / s.mass[i]};
      const double rowLimit = dampedVerletLimit(row.omegaSquared, row.dampingRate);
      if (rowLimit < limit) {
        limit = rowLimit;
        bounds[i] = row;
      }
    }
  }
  return bounds;
}

double dampedVerletLimit(double omegaSquared, double dampingRate) {
  const double halfRate = 0.5 * dampingRate;
  const double denominator = halfRate + std::sqrt(omegaSquared + halfRate * halfRate);
  return denominator > 0.0 ? 2.0 / denominator : INFINITY;
}

double stabilityLimit(const std::vector<ParticleFrequencyBound>& bounds) {
  double limit = INFINITY;
  for (const ParticleFrequencyBound& b : bounds) limit = std::min(limit, dampedVerletLimit(b.omegaSquared, b.dampingRate));
  return limit;
}

double stableTimeStep(const System& s, double safetyFactor) {
  return safetyFactor * stabilityLimit(particleFrequencyBounds(s));
}

MassScaling scaleLightParticles(System& s, double fraction) {
  MassScaling result;
  const std::uint32_t n = s.particleCount();
  const std::vector<double> original = s.mass;
  for (std::uint32_t i = 0; i < n; ++i) result.totalMass += s.inverseMass[i] > 0.0 ? s.mass[i] : 0.0;
  if (!(fraction > 0.0)) return result;
  std::vector<ParticleFrequencyBound> bounds = particleFrequencyBounds(s);
  std::vector<double> limits;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.inverseMass[i] > 0.0) limits.push_back(dampedVerletLimit(bounds[i].omegaSquared, bounds[i].dampingRate));
  }
  if (limits.empty()) return result;
  std::nth_element(limits.begin(), limits.begin() + static_cast<std::ptrdiff_t>(limits.size() / 2), limits.end());
  result.target = fraction * limits[limits.size() / 2];
  const double target = result.target;
  for (int pass = 0; pass < 4; ++pass) {
    bool scaled = false;
    for (std::uint32_t i = 0; i < n; ++i) {
      const ParticleFrequencyBound& b = bounds[i];
      if (s.inverseMass[i] == 0.0 || dampedVerletLimit(b.omegaSquared, b.dampingRate) >= target) continue;
      const double room = 1.0 - 0.5 * target * b.dampingRate;
      if (!(room > 0.0)) continue;  // its damping alone holds it below the target
      const double sigma = (1.0 + 1e-12) * target * target * b.omegaSquared / (4.0 * room);
      if (!(sigma > 1.0)) continue;
      s.mass[i] *= sigma;
      s.inverseMass[i] /= sigma;
      s.inverseInertia[i] /= sigma;
      scaled = true;
    }
    if (!scaled) break;
    BondArrays& bonds = s.bonds;
    for (std::size_t k = 0; k < bonds.size(); ++k) {
      const double mi = s.mass[bonds.first[k]], mj = s.mass[bonds.second[k]];
      bonds.reducedMass[k] = mi * mj / (mi + mj);
    }
    bounds = particleFrequencyBounds(s);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.mass[i] == original[i]) continue;
    ++result.particles;
    result.addedMass += s.mass[i] - original[i];
    result.largestFactor = std::max(result.largestFactor, s.mass[i] / original[i]);
  }
  return result;
}

}  // namespace polycrack

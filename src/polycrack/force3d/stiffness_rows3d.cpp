#include "polycrack/force3d/stiffness_rows3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycrack {
namespace {

// One strain row over (u_i, th_i, u_j, th_j).
using Row12 = std::array<double, 12>;

void put(Row12* row, int block, Vec3 v) {
  (*row)[static_cast<std::size_t>(3 * block)] += v.x;
  (*row)[static_cast<std::size_t>(3 * block + 1)] += v.y;
  (*row)[static_cast<std::size_t>(3 * block + 2)] += v.z;
}

// a . (u_j + th_j x s_j - u_i - th_i x s_i) = -a . u_i - (s_i x a) . th_i + a . u_j + (s_j x a) . th_j
Row12 pointRow(Vec3 a, Vec3 armI, Vec3 armJ) {
  Row12 r{};
  put(&r, 0, -a);
  put(&r, 1, -cross(armI, a));
  put(&r, 2, a);
  put(&r, 3, cross(armJ, a));
  return r;
}
// a . (th_j - th_i)
Row12 rotationRow(Vec3 a) {
  Row12 r{};
  put(&r, 1, -a);
  put(&r, 3, a);
  return r;
}
// The end rotation about k against the chord, k . th - (k x e) . (u_j - u_i) / L (end = 1: i, 3: j)
Row12 endRotationRow(Vec3 k, Vec3 e, double L, int end) {
  Row12 r{};
  const Vec3 c = (1.0 / L) * cross(k, e);
  put(&r, 0, c);
  put(&r, 2, -c);
  put(&r, end, k);
  return r;
}

// An element's K = B^T D B as its strain rows with D in 1x1 and symmetric 2x2 blocks.
struct ElementRows {
  struct Block {
    Row12 a{}, b{};
    double daa = 0.0, dab = 0.0, dbb = 0.0;  // D of the block; a single row has dab = dbb = 0
    bool pair = false;
  };
  std::array<Block, 8> blocks;
  int count = 0;
  void single(const Row12& a, double d) {
    if (d == 0.0) return;
    blocks[static_cast<std::size_t>(count++)] = {a, {}, d, 0.0, 0.0, false};
  }
  void pair(const Row12& a, const Row12& b, double daa, double dab, double dbb) {
    blocks[static_cast<std::size_t>(count++)] = {a, b, daa, dab, dbb, true};
  }
};

// The stiffness and damping rows of a bond at its current configuration.
void bondRows(const BondRest3D& bond, double damping, const BondEnd3D& i, const BondEnd3D& j, ElementRows* k,
              ElementRows* c) {
  const BondFrames3D f = bondFrames3D(bond, i, j);
  if (bond.kind == BondLaw3DKind::RigidBodySpring) {
    const Vec3 n = rotate(f.mean, {1.0, 0.0, 0.0});
    const Vec3 m1 = rotate(f.mean, {0.0, 1.0, 0.0});
    const Vec3 m2 = rotate(f.mean, {0.0, 0.0, 1.0});
    // the force acts at the midpoint of the two material points; at rest they coincide
    const Vec3 point = 0.5 * ((i.position + f.armI) + (j.position + f.armJ));
    const Vec3 armI = point - i.position, armJ = point - j.position;
    const Vec3 kt = bond.translationStiffness, kr = bond.rotationStiffness;
    k->single(pointRow(n, armI, armJ), kt.x);
    k->single(pointRow(m1, armI, armJ), kt.y);
    k->single(pointRow(m2, armI, armJ), kt.z);
    k->single(rotationRow(n), kr.x);
    k->single(rotationRow(m1), kr.y);
    k->single(rotationRow(m2), kr.z);
    c->single(pointRow(n, armI, armJ), bond.reducedMass * damping);
    return;
  }
  const Vec3 e = f.axis;
  const Vec3 y = rotate(f.chord, {0.0, 1.0, 0.0});
  const Vec3 z = rotate(f.chord, {0.0, 0.0, 1.0});
  const double L = f.length;
  Row12 axial{};
  put(&axial, 0, -e);
  put(&axial, 2, e);
  k->single(axial, bond.translationStiffness.x);
  k->single(rotationRow(e), bond.rotationStiffness.x);
  const double by = bond.rotationStiffness.y, py = bond.shearParameterY;
  const double bz = bond.rotationStiffness.z, pz = bond.shearParameterZ;
  k->pair(endRotationRow(y, e, L, 1), endRotationRow(y, e, L, 3), by * (4.0 + py), by * (2.0 - py),
          by * (4.0 + py));
  k->pair(endRotationRow(z, e, L, 1), endRotationRow(z, e, L, 3), bz * (4.0 + pz), bz * (2.0 - pz),
          bz * (4.0 + pz));
  c->single(axial, bond.reducedMass * damping);
}

void contactRows(const ContactSite3D& s, Vec3 xi, Vec3 xj, ElementRows* k, ElementRows* c) {
  const Vec3 n = s.normal;
  // two unit tangents of the contact plane
  const Vec3 helper = std::abs(n.x) < 0.6 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 t1 = normalized(cross(n, helper));
  const Vec3 t2 = cross(n, t1);
  const Vec3 armI = s.point - xi, armJ = s.point - xj;
  k->single(pointRow(n, armI, armJ), s.normalStiffness);
  k->single(pointRow(t1, armI, armJ), s.tangentialStiffness);
  k->single(pointRow(t2, armI, armJ), s.tangentialStiffness);
  c->single(pointRow(n, armI, armJ), s.normalDamping);
  c->single(pointRow(t1, armI, armJ), s.tangentialDamping);
  c->single(pointRow(t2, armI, armJ), s.tangentialDamping);
}

void addOuter(ElementMatrix3D* m, const Row12& a, const Row12& b, double d) {
  for (std::size_t r = 0; r < 12; ++r) {
    if (a[r] == 0.0) continue;
    for (std::size_t c = 0; c < 12; ++c) m->entry[12 * r + c] += d * a[r] * b[c];
  }
}

ElementMatrix3D assemble(const ElementRows& rows) {
  ElementMatrix3D m;
  for (int n = 0; n < rows.count; ++n) {
    const ElementRows::Block& k = rows.blocks[static_cast<std::size_t>(n)];
    addOuter(&m, k.a, k.a, k.daa);
    if (k.pair) {
      addOuter(&m, k.a, k.b, k.dab);
      addOuter(&m, k.b, k.a, k.dab);
      addOuter(&m, k.b, k.b, k.dbb);
    }
  }
  return m;
}

// A row in the scaled coordinates: translation components times sqrt(1/m), rotation components
// turned into the principal frame (R^T w) times sqrt(1/I_k); the side of a rig body is zero.
Row12 scaled(const Row12& r, const RigidInertia3D& bodies, std::uint32_t i, std::uint32_t j) {
  Row12 out{};
  const std::uint32_t ends[2] = {i, j};
  for (int side = 0; side < 2; ++side) {
    const std::uint32_t p = ends[side];
    if (p == kRigBody) continue;
    const std::size_t o = static_cast<std::size_t>(6 * side);
    const double sm = std::sqrt(bodies.inverseMass[p]);
    for (std::size_t k = 0; k < 3; ++k) out[o + k] = sm * r[o + k];
    const Vec3 body = rotateInverse(bodies.orientation[p], {r[o + 3], r[o + 4], r[o + 5]});
    const Vec3 si = bodies.inversePrincipalInertia[p];
    out[o + 3] = std::sqrt(si.x) * body.x;
    out[o + 4] = std::sqrt(si.y) * body.y;
    out[o + 5] = std::sqrt(si.z) * body.z;
  }
  return out;
}

// Adds the row sums of |B~^T D B~| to the rows of particles i and j.
void addRowSums(const ElementRows& rows, const RigidInertia3D& bodies, std::uint32_t i, std::uint32_t j,
                std::vector<double>* sums) {
  ElementRows s;
  s.count = rows.count;
  for (int n = 0; n < rows.count; ++n) {
    ElementRows::Block b = rows.blocks[static_cast<std::size_t>(n)];
    b.a = scaled(b.a, bodies, i, j);
    if (b.pair) b.b = scaled(b.b, bodies, i, j);
    s.blocks[static_cast<std::size_t>(n)] = b;
  }
  const ElementMatrix3D m = assemble(s);
  const std::uint32_t ends[2] = {i, j};
  for (int side = 0; side < 2; ++side) {
    if (ends[side] == kRigBody) continue;
    for (int r = 0; r < 6; ++r) {
      double sum = 0.0;
      for (int c = 0; c < 12; ++c) sum += std::abs(m(6 * side + r, c));
      (*sums)[6 * static_cast<std::size_t>(ends[side]) + static_cast<std::size_t>(r)] += sum;
    }
  }
}

BondEnd3D endOf(const RigidInertia3D& bodies, std::uint32_t p) {
  BondEnd3D e;
  e.position = bodies.position[p];
  e.orientation = bodies.orientation[p];
  return e;
}

}  // namespace

void bondElementMatrices3D(const BondRest3D& bond, double damping, const BondEnd3D& i, const BondEnd3D& j,
                           ElementMatrix3D* stiffness, ElementMatrix3D* dampingMatrix) {
  ElementRows k, c;
  bondRows(bond, damping, i, j, &k, &c);
  *stiffness = assemble(k);
  *dampingMatrix = assemble(c);
}

void addBondRows3D(const BondRest3D& bond, double damping, std::uint32_t i, std::uint32_t j,
                   const RigidInertia3D& bodies, FrequencyRows3D* rows) {
  ElementRows k, c;
  bondRows(bond, damping, endOf(bodies, i), endOf(bodies, j), &k, &c);
  addRowSums(k, bodies, i, j, &rows->stiffness);
  addRowSums(c, bodies, i, j, &rows->damping);
}

void addContactRows3D(const ContactSite3D& site, const RigidInertia3D& bodies, FrequencyRows3D* rows) {
  ElementRows k, c;
  const Vec3 xi = bodies.position[site.i];
  const Vec3 xj = site.j == kRigBody ? site.point : bodies.position[site.j];
  contactRows(site, xi, xj, &k, &c);
  addRowSums(k, bodies, site.i, site.j, &rows->stiffness);
  addRowSums(c, bodies, site.i, site.j, &rows->damping);
}

double dampedVerletLimit3D(double omegaSquared, double dampingRate) {
  const double denominator = 0.5 * dampingRate + std::sqrt(omegaSquared + 0.25 * dampingRate * dampingRate);
  return denominator > 0.0 ? 2.0 / denominator : std::numeric_limits<double>::infinity();
}

std::vector<FrequencyBound3D> frequencyBounds3D(const FrequencyRows3D& rows) {
  const std::size_t n = rows.stiffness.size() / 6;
  std::vector<FrequencyBound3D> out(n);
  for (std::size_t p = 0; p < n; ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < 6; ++r) {
      const double w2 = rows.stiffness[6 * p + r], g = rows.damping[6 * p + r];
      const double limit = dampedVerletLimit3D(w2, g);
      if (limit < best) {
        best = limit;
        out[p] = {w2, g};
      }
    }
  }
  return out;
}

double stabilityLimit3D(const std::vector<FrequencyBound3D>& bounds) {
  double limit = std::numeric_limits<double>::infinity();
  for (const FrequencyBound3D& b : bounds)
    limit = std::min(limit, dampedVerletLimit3D(b.omegaSquared, b.dampingRate));
  return limit;
}

}  // namespace polycrack

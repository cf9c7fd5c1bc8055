#pragma once
// A generated 3D specimen (specimen3d/) as free rigid bodies joined by the 3D bonds of
// force3d/bond_laws3d: the plain arrays a 3D step works on, for the physics tests of the 3D laws.
// Each cell's frame is its principal frame (core/principal_axes), at rest.
#include <cstdint>
#include <vector>

#include "polycrack/core/principal_axes.hpp"
#include "polycrack/core/quaternion.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"
#include "polycrack/integrate/rigid_rotation.hpp"
#include "polycrack/sim3d/system3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack::testing {

struct BondedSpecimen3D {
  std::vector<Vec3> position, velocity, force, torque, inversePrincipalInertia;
  std::vector<Quaternion> orientation, rotationMomentum;
  std::vector<double> mass, inverseMass;
  std::vector<BondRest3D> bonds;
  std::vector<std::uint32_t> first, second;
  std::vector<std::uint8_t> broken;

  std::size_t size() const { return position.size(); }
  RigidBodyArrays arrays() {
    return {position.data(), velocity.data(), orientation.data(), rotationMomentum.data(),
            force.data(),    torque.data(),   inverseMass.data(), inversePrincipalInertia.data()};
  }
  // The world angular velocity of particle k: q (I^-1 L_b) q*.
  Vec3 angularVelocity(std::size_t k) const {
    const Vec3 lb = bodyAngularMomentum(orientation[k], rotationMomentum[k]);
    const Vec3 s = inversePrincipalInertia[k];
    return rotate(orientation[k], {s.x * lb.x, s.y * lb.y, s.z * lb.z});
  }
  BondEnd3D end(std::size_t k) const {
    return {position[k], orientation[k], velocity[k], angularVelocity(k)};
  }
};

// A 3D box specimen, width x height x depth [m], particle size a [m], disorder [-] (1: the
// fully random lattice), random stream `seed`.
inline SpecimenParameters boxSpecimen3D(double width, double height, double depth, double a,
                                        std::uint64_t seed, double disorder = 1.0) {
  SpecimenParameters p;
  p.dimensions = 3;
  p.width = width;
  p.height = height;
  p.depth = depth;
  p.particleSize = a;
  p.disorder = disorder;
  p.seed = seed;
  return p;
}

inline BondFace3D bondFace(const FaceBonds& b, std::size_t k) { return bondFace3D(b, k); }

// The specimen's cells as bodies of density rho [kg/m^3], every bond of the given kind.
inline BondedSpecimen3D bondedSpecimen3D(const Specimen3D& s, double density, BondLaw3DKind kind,
                                         const BondMaterial3D& material) {
  BondedSpecimen3D b;
  const std::size_t n = static_cast<std::size_t>(s.cellCount());
  b.position = s.centroid;
  b.velocity.assign(n, {});
  b.force.assign(n, {});
  b.torque.assign(n, {});
  b.rotationMomentum.assign(n, {0.0, 0.0, 0.0, 0.0});
  for (std::size_t k = 0; k < n; ++k) {
    const double m = density * s.volume[k];
    const PrincipalAxes axes = principalAxes(density * s.inertia[k]);
    b.mass.push_back(m);
    b.inverseMass.push_back(1.0 / m);
    b.inversePrincipalInertia.push_back({1.0 / axes.moments.x, 1.0 / axes.moments.y, 1.0 / axes.moments.z});
    b.orientation.push_back(quaternionFromMatrix(transpose(axes.axes)));
  }
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(s.bonds.cellA[k]),
                      j = static_cast<std::size_t>(s.bonds.cellB[k]);
    b.first.push_back(static_cast<std::uint32_t>(i));
    b.second.push_back(static_cast<std::uint32_t>(j));
    b.bonds.push_back(makeBondRest3D(kind, material, bondFace(s.bonds, k), b.position[i], b.orientation[i],
                                     b.mass[i], b.position[j], b.orientation[j], b.mass[j]));
  }
  b.broken.assign(b.bonds.size(), 0);
  return b;
}

}  // namespace polycrack::testing

#include "polycrack/sim/system_builder.hpp"

#include "polycrack/force/bond_forces.hpp"

namespace polycrack {

System buildSystem(const Specimen& specimen, const SimulationParameters& parameters) {
  System s;
  const MaterialParameters& material = parameters.material;
  s.thickness = parameters.specimen.thickness;
  s.gravity = parameters.world.gravity;
  s.contactLaw = {material.contactStiffness, s.thickness, material.normalDamping, material.tangentialDamping,
                  material.friction};
  s.bondLaw = {parameters.bonds.model, parameters.bonds.maxStrain, parameters.bonds.maxRotation,
               parameters.bonds.damping};
  const std::size_t n = specimen.particles.size();
  for (const ConvexPolygon& polygon : specimen.particles) addParticle(s, polygon, material.density);
  if (parameters.bonds.model != BondModel::None) {
    const double shearFlexibility = beamShearFlexibility(parameters.bonds);
    for (const BondSite& site : specimen.bonds) {
      addBond(s, site.i, site.j, site.sharedEdgeLength, parameters.bonds.stiffness, shearFlexibility);
    }
  }
  // Scratch sized once: a dense packing has about 3-4 candidate pairs per particle.
  s.candidates.reserve(8 * n);
  s.contacts.particlePairs.reserve(8 * n);
  s.pairMemory.reserve(8 * n);
  return s;
}

}  // namespace polycrack

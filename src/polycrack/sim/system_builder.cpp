#include "polycrack/sim/system_builder.hpp"

#include "polycrack/core/parallel.hpp"
#include "polycrack/force/bond_failure_surface.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/force/strength_scatter.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/sim/step_workspace.hpp"

namespace polycrack {

System buildSystem(const Specimen& specimen, const SimulationParameters& parameters) {
  System s;
  s.threadCount = runThreadCount(parameters.run.threads);
  const MaterialParameters& material = parameters.material;
  s.thickness = parameters.specimen.thickness;
  s.gravity = parameters.world.gravity;
  s.contactLaw = {material.contactStiffness, s.thickness, material.normalDamping, material.tangentialDamping,
                  material.friction};
  s.bondLaw = {parameters.bonds.model, parameters.bonds.maxStrain, parameters.bonds.maxRotation,
               parameters.bonds.damping, parameters.bonds.beamTheory, parameters.bonds.failure};
  if (s.bondLaw.failure == BondFailure::Surface) s.bondLaw.surface = bondFailureConstants(parameters.bonds.surface);
  const std::size_t n = specimen.particles.size();
  for (const ConvexPolygon& polygon : specimen.particles) addParticle(s, polygon, material.density);
  const MesostructureParameters& meso = parameters.specimen.mesostructure;
  const bool phased = !specimen.phase.empty();
  if (phased) {
    s.phase.reserve(n);
    for (Phase p : specimen.phase) s.phase.push_back(static_cast<std::uint8_t>(p));
  }
  if (parameters.bonds.model != BondModel::None) {
    const double shearFlexibility = beamShearFlexibility(parameters.bonds);
    // Per phase pair (PhasePair order): E_b, E_b / (kappa G_b) and the strength as the [bonds]
    // values times the pair's scales; without aggregates every bond is mortar-mortar of scale 1,
    // which gives today's lattice bit for bit (1.0 * x == x).
    // The mortar scales apply to a lattice without aggregates too.
    const PhaseBondScales* scales[3] = {&meso.mortar, &meso.interface, &meso.aggregate};
    StrengthScatter scatter(meso);
    for (const BondSite& site : specimen.bonds) {
      const PhasePair pair = phased ? phasePairOf(specimen.phase[site.i], specimen.phase[site.j]) : PhasePair::MortarMortar;
      const PhaseBondScales& scale = *scales[static_cast<int>(pair)];
      const double strengthFactor = scale.strength * scatter.draw();
      addBond(s, site.i, site.j, site.sharedEdgeLength, scale.stiffness * parameters.bonds.stiffness,
              scale.shearFlexibility * shearFlexibility, strengthFactor);
      if (phased) s.bonds.phasePair.push_back(static_cast<std::uint8_t>(pair));
    }
  }
  // The few particles that would set the step of the whole specimen (slivers) get more mass.
  scaleLightParticles(s, parameters.run.massScaling);
  // Scratch sized once: a dense packing has about 3-4 candidate pairs per particle.
  stepWorkspace(s).candidates.reserve(8 * n);
  stepWorkspace(s).contacts.particlePairs.reserve(8 * n);
  stepWorkspace(s).pairMemory.reserve(8 * n);
  return s;
}

}  // namespace polycrack

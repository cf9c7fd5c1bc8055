#pragma once
// The step's fused sweep over the particles (sim/step computeForces): for each particle i in
// increasing index,
//   1. its candidate pairs (i, j), j > i: narrow phase (contact/narrow_phase detectPair) for all
//      of them, then for each contact its kind's evaluation (force/particle_contact.hpp
//      ParticleContact::evaluate: the overlap-area law) -> slot k;
//   2. its intact bonds (i, j), j > i: force and break rule of the law's bond kind
//      (force/bond_forces evaluateBond<K>; the sweep is instantiated per kind, force/bond_kinds);
//   3. the gather of i: external load, then its contact slots as second and as first, its body
//      slots, its bonds, each in increasing slot (bond) index, exactly the order of the separate
//      gather pass it replaces, so the same bits.
// Step 3 of i needs steps 1 and 2 of every h < i that shares a pair or bond with i. In one sweep
// they are done; with T threads each takes a contiguous range [a, b) of particles, and the few
// particles of a range whose partners reach below a (a lattice row or so) are gathered after the
// parallel loop. Either way each particle's sums run in the same order: any thread count, and
// any split into ranges, gives the same bits. The ranges follow the threads' timings: after each
// sweep every boundary moves a quarter of the way (at most n / 256 particles) towards the split
// that would have given the threads equal times (System::sweepRanges), since the work per
// particle is not uniform (new contacts, the search of their crossing edges, gather near the
// loaded platen).
//
// Why fused: the slots (80 bytes per pair) and the bond force slots are written and read back
// while in cache (a partner's slots are at most a lattice row behind), instead of streaming both
// arrays from memory a second time in a separate gather (bench/README.md, "Memory per particle").
//
// Needs: world polygons, the neighbour list and its incidence, the bond incidence, and the body
// slots with their order by particle (ContactList::bodySlotsByParticle), all of this step.
//
// With a closing kick h [s] (sim/step's step()), each particle also gets the scheme's second half
// kick v += h (F/m + g), omega += h tau/theta (integrate/verlet kickParticle) right after its
// gather: by then every pair and bond that reads its velocity has been evaluated (its own row,
// and the rows of its partners, which come before it in its thread's range or defer it), so the
// forces are those of the unkicked velocities, as with a separate kick pass: the same bits.
#include <optional>

namespace polycrack {
struct System;

void sweepParticles(System& system, std::optional<double> closingKick = std::nullopt);

}  // namespace polycrack

#pragma once
// The System in three parts, each described once by a visit (core/state_archive.hpp) that serves
// its save, its load into the existing storage, the fingerprint and the compare mode:
//   state      what a run advances: the particles' motion and forces, the bodies' motion and
//              control state, the bonds' state, the breaks, the clock (visitSystemState);
//   workspace  the step's own data (sim/): the candidate pairs and contact slots of the last
//              evaluation, the pair memory, the neighbour list's build positions, the travel, the
//              narrow-phase counters (visitStepWorkspace; its other parts - the list's incidence,
//              body reach, bond incidence, sweep ranges - are rebuilt by the step);
//   constants  what a run never changes: the specimen, the laws, the rig (visitSystemConstants).
// A checkpoint's SYST section holds the state's visit, then the workspace's (the byte order of
// checkpoint format 9). The evolving state of a System in binary form (checkpoints,
// checkpoint/checkpoint): everything that a step reads and that is not rebuilt from the
// specimen and the parameters.
//   saved:   positions, velocities, angles, angular velocities, external loads, forces and
//            torques of the last evaluation; bodies (polygon, velocity, friction, displacement,
//            reaction, the servo's filtered forces; the control kind and the number of gripped
//            particles are checked against the test's); bonds' broken flags, strains and force slots; every break record; dt,
//            time, step count; the candidate pairs and contact slots of the last evaluation
//            (read by analysis between steps); the previous generation of the separation cache
//            (it decides the narrow-phase route of the next step); the narrow-phase counters.
//   rebuilt: masses, shapes, radii, bond rest geometry and stiffness (from the specimen and the
//            parameters, bit-reproducible), world polygons (placeShape of position and angle,
//            exactly as the step computes them), the linked cells and the pair scratch
//            (rebuilt from scratch by every step).
// A System loaded into one built from the same specimen and parameters continues bit for bit as
// the saved one would have.
#include <cstdint>
#include <optional>

#include "polycrack/core/binary_stream.hpp"
#include "polycrack/core/state_archive.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {

void saveSystemState(BinaryWriter& out, const System& system);

// Reads what saveSystemState wrote into `system`, which must have been built from the same
// specimen and parameters (same particle, bond and body counts). Every index read is checked.
// Throws BinaryFormatError; `system` is then partly overwritten and must be discarded.
void loadSystemState(BinaryReader& in, System& system);

// FNV-1a hash of the constants' fingerprinting visit (counts, initial positions, masses,
// inertia, shapes, bond ends, rest lengths and stiffnesses, the laws; the mesostructure's
// strengths and phases where present; not the constants rebuilt from these): equal for two
// Systems built from the same specimen and parameters, so a checkpoint can tell whether the
// regenerated specimen is the one it was written from.
std::uint64_t systemFingerprint(const System& system);

// Compare mode: the first field, in visit order, where two Systems' state, workspace or
// constants differ bit for bit (NaN payloads included); nullopt when that part is equal.
std::optional<FieldDifference> firstStateDifference(const SystemState& a, const SystemState& b);
std::optional<FieldDifference> firstWorkspaceDifference(const System& a, const System& b);
std::optional<FieldDifference> firstConstantDifference(const System& a, const System& b);

}  // namespace polycrack

#pragma once
// Candidate pairs (from the broad phase) and the per-pair contact slots (from the narrow phase
// and the contact law). Slot k belongs to candidate k, so every pair writes only its own slot and
// the gather sums the slots in candidate order: the same result for any thread count.
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct CandidatePairs {
  std::vector<std::uint32_t> first;   // particle index i < j
  std::vector<std::uint32_t> second;  // particle index j
  std::size_t size() const { return first.size(); }
  void clear() { first.clear(); second.clear(); }
  void reserve(std::size_t n) { first.reserve(n); second.reserve(n); }
};

// Particle-body candidates: the rig body's index and the particle's.
struct BodyCandidates {
  std::vector<std::uint32_t> body;
  std::vector<std::uint32_t> particle;
  std::size_t size() const { return body.size(); }
  void clear() { body.clear(); particle.clear(); }
};

// Result of one pair's contact: geometry and the force it exerts. The fields the gather reads
// every step (active, force, torques) come first: 40 of the 80 bytes, so the gather touches one
// cache line per slot where it can.
struct ContactSlot {
  bool active = false;     // overlap area > 0
  std::uint32_t written = 0;  // the force evaluation that wrote the slot (SweepRanges::evaluation),
                              // for the gather's check that it reads this evaluation's slots;
                              // in the padding after `active`, not saved
  Vec2 force{};            // force on the second body; the first gets -force [N]
  double torqueFirst = 0.0;   // torque on the first body about its centroid [N m]
  double torqueSecond = 0.0;  // torque on the second body [N m]
  double area = 0.0;       // overlap area [m^2]
  Vec2 normal{};           // unit, from the first body to the second
  Vec2 point{};            // force point: midpoint of the contact line [m]
};

struct ContactList {
  std::vector<ContactSlot> particlePairs;  // slot k <-> CandidatePairs entry k
  BodyCandidates bodyCandidates;
  std::vector<ContactSlot> bodyPairs;      // first = body, second = particle
  std::vector<std::uint32_t> bodySlotsByParticle;  // body slot indices sorted by (particle, slot)
  std::size_t activeCount = 0;             // active particle-particle + particle-body contacts
};

}  // namespace polycrack

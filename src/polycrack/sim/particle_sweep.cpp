#include "polycrack/sim/particle_sweep.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "polycrack/contact/narrow_phase.hpp"
#include "polycrack/core/assert.hpp"
#include "polycrack/core/parallel.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/force/contact_kinds.hpp"
#include "polycrack/integrate/verlet.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/sim/step_workspace.hpp"

namespace polycrack {
namespace {

struct SweepCounts {
  NarrowPhaseStatistics narrowPhase;
  std::size_t activePairs = 0;
  int newBreaks = 0;
};

// Step 1a for candidate k = (p, q): slot k gets the outcome and, for a contact, its geometry
// (step 1b, its force, is the contact kind's: ParticleContact::evaluate).
inline void detectSlot(System& s, std::size_t k, SweepCounts* counts) {
  const std::uint32_t p = stepWorkspace(s).candidates.first[k], q = stepWorkspace(s).candidates.second[k];
  ContactSlot& c = stepWorkspace(s).contacts.particlePairs[k];
  ContactGeometry g;
  const PairOutcome outcome = detectPair(s.worldPolygon, s.position, s.boundingRadius, stepWorkspace(s).travel.travel, p, q,
                                           &stepWorkspace(s).pairMemory[k], &g);
  countOutcome(outcome, &counts->narrowPhase);
  if constexpr (kDebugValidation) c.written = stepWorkspace(s).sweepRanges.evaluation;
  c.active = isContact(outcome);
  if (!c.active) return;
  c.area = g.area;
  c.normal = g.normal;
  c.point = g.point;
}

// Steps 1 and 2 for particle i: its pairs and its intact bonds (of kind K) as the first particle.
template <class K>
inline void evaluateRow(System& s, std::uint32_t i, SweepCounts* counts) {
  const NeighbourList& list = stepWorkspace(s).neighbours;
  // The geometry of the row's pairs first, then their laws: each pair's geometry ends in a square
  // root and a division that its law waits for, and the next pair's geometry, independent of
  // them, runs meanwhile (the same arithmetic in the same order per slot: the same bits).
  const std::uint32_t begin = list.firstStart[i], end = list.firstStart[i + 1];
  for (std::uint32_t k = begin; k < end; ++k) detectSlot(s, k, counts);
  for (std::uint32_t k = begin; k < end; ++k) {
    ContactSlot& c = stepWorkspace(s).contacts.particlePairs[k];
    const CandidatePairs& pairs = stepWorkspace(s).candidates;
    if (c.active) ParticleContact::evaluate(s, pairs.first[k], pairs.second[k], &c);
  }
  BondIncidence& inc = stepWorkspace(s).bondIncidence;
  for (std::uint32_t e = inc.firstStart[i]; e < inc.firstStart[i + 1]; ++e) {
    const std::size_t k = inc.asFirst[e];
    if (s.bonds.broken[k]) continue;
    if constexpr (kDebugValidation) inc.written[k] = stepWorkspace(s).sweepRanges.evaluation;
    if (evaluateBond<K>(s, k)) ++counts->newBreaks;
  }
}

// True when every contact (of every contact kind, force/contact_kinds.hpp) and every bond in
// which i is the second body has its first at or above a: a sweep that started at a has
// evaluated them before reaching i.
inline bool partnersFrom(const System& s, std::uint32_t i, std::uint32_t a) {
  return ContactKinds::partnersFrom(s.workspace(), i, a) && bondPartnersFrom(s.workspace(), i, a);
}

// First entry of the body slots' particle order with particle >= i.
std::size_t firstBodySlotFrom(const System& s, std::uint32_t i) {
  const std::vector<std::uint32_t>& order = stepWorkspace(s).contacts.bodySlotsByParticle;
  const std::vector<std::uint32_t>& particle = stepWorkspace(s).contacts.bodyCandidates.particle;
  return static_cast<std::size_t>(
      std::partition_point(order.begin(), order.end(), [&](std::uint32_t k) { return particle[k] < i; }) -
      order.begin());
}

// Branch-free selections for the gather, by bit masks (GCC 12 compiles the plain `?:` on doubles
// to a branch): whether a slot is active, or which end of a bond a particle is, is data that a
// branch predictor guesses wrong about once in a few times, and each miss costs more than the
// whole term. Same bits as the `if` they replace.
inline std::uint64_t maskOf(bool b) { return -static_cast<std::uint64_t>(b); }  // all ones when true

// The term b when `keep`, else -0.0: the exact identity of addition (x + -0.0 == x for every x,
// either zero included), so that a sum takes or skips a term.
inline double termOrIdentity(bool keep, double b) {
  const std::uint64_t m = maskOf(keep);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(b) & m) | (~m & 0x8000000000000000ull));
}
inline Vec2 termOrIdentity(bool keep, Vec2 b) { return {termOrIdentity(keep, b.x), termOrIdentity(keep, b.y)}; }

// -b when `negate`, else b: a flip of the sign bit is exactly IEEE negation, and a + (-b) == a - b.
inline double negatedIf(bool negate, double b) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(b) ^ (maskOf(negate) & 0x8000000000000000ull));
}
inline Vec2 negatedIf(bool negate, Vec2 b) { return {negatedIf(negate, b.x), negatedIf(negate, b.y)}; }

// a when `pickA`, else b.
inline double either(bool pickA, double a, double b) {
  const std::uint64_t m = maskOf(pickA);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) | (std::bit_cast<std::uint64_t>(b) & ~m));
}

// The gather's check (a validation of Debug builds, core/assert.hpp: the stamps are written only
// there, off the optimised step's path) that every slot it reads was written by this force evaluation: a kind whose slots the sweep does not evaluate, or an incidence that
// does not match its slots, fails it instead of summing the last evaluation's forces.
constexpr const char* kUnwrittenSlot = "the gather reads a slot not written in this force evaluation";

// Step 3 for particle i. `bodyCursor` is an entry of the body slots' particle order at or before
// i's first; it returns past i's last.
void gatherParticle(System& s, std::uint32_t i, std::size_t* bodyCursor, SweepCounts* counts) {
  const std::vector<ContactSlot>& pairs = stepWorkspace(s).contacts.particlePairs;
  const NeighbourList& list = stepWorkspace(s).neighbours;
  [[maybe_unused]] const std::uint32_t evaluation = stepWorkspace(s).sweepRanges.evaluation;
  Vec2 force = s.externalForce[i];
  double torque = 0.0;
  for (std::uint32_t a = list.secondStart[i]; a < list.secondStart[i + 1]; ++a) {
    const ContactSlot& c = pairs[list.asSecond[a]];
    POLYCRACK_VALIDATE(c.written == evaluation, kUnwrittenSlot);
    force += termOrIdentity(c.active, c.force);
    torque += termOrIdentity(c.active, c.torqueSecond);
  }
  for (std::uint32_t k = list.firstStart[i]; k < list.firstStart[i + 1]; ++k) {
    const ContactSlot& c = pairs[k];
    POLYCRACK_VALIDATE(c.written == evaluation, kUnwrittenSlot);
    counts->activePairs += c.active;  // each active pair counted once, at its first particle
    force += termOrIdentity(c.active, -c.force);  // a + (-b) == a - b exactly
    torque += termOrIdentity(c.active, c.torqueFirst);
  }
  const std::vector<std::uint32_t>& order = stepWorkspace(s).contacts.bodySlotsByParticle;
  const std::vector<std::uint32_t>& bodyParticle = stepWorkspace(s).contacts.bodyCandidates.particle;
  std::size_t w = *bodyCursor;
  while (w < order.size() && bodyParticle[order[w]] < i) ++w;
  for (; w < order.size() && bodyParticle[order[w]] == i; ++w) {
    const ContactSlot& c = stepWorkspace(s).contacts.bodyPairs[order[w]];
    POLYCRACK_VALIDATE(c.written == evaluation, kUnwrittenSlot);
    if (!c.active) continue;
    force += c.force;
    torque += c.torqueSecond;
  }
  *bodyCursor = w;
  const BondArrays& b = s.bonds;
  const BondIncidence& inc = stepWorkspace(s).bondIncidence;
  for (std::uint32_t e = inc.start[i]; e < inc.start[i + 1]; ++e) {
    const std::uint32_t k = inc.entries[e] >> 1;
    if (b.broken[k]) continue;
    POLYCRACK_VALIDATE(inc.written[k] == evaluation, kUnwrittenSlot);
    const bool second = (inc.entries[e] & 1u) != 0;
    force += negatedIf(second, b.forceOnFirst[k]);
    torque += either(second, b.torqueSecond[k], b.torqueFirst[k]);
  }
  s.force[i] = force;
  s.torque[i] = torque;
}

// The ranges of a team of `threads` over n particles: those of the last sweep when the team and
// n are the same, else the even split (range t begins at floor(n t / T)).
void prepareRanges(SweepRanges* r, std::size_t n, int threads) {
  const std::size_t team = static_cast<std::size_t>(threads);
  if (r->start.size() == team + 1 && r->start[team] == n) return;
  r->start.resize(team + 1);  // allocates only when the team grows
  for (std::size_t t = 0; t <= team; ++t) r->start[t] = static_cast<std::uint32_t>(n * t / team);
  r->seconds.assign(team, 0.0);
  r->deferredEnd.assign(team, 0);
}

// After a sweep: each inner boundary moves towards the split that would have given every thread
// the same time, taking each thread's time as spread evenly over its particles, by a quarter of
// the way and by at most n / 256 particles per sweep, so that one thread's pause (a shared
// machine) shifts little. The ranges decide only which thread evaluates what: any split gives
// the same bits.
void balanceRanges(SweepRanges* r) {
  const std::size_t team = r->seconds.size();
  if (team < 2) return;
  double total = 0.0;
  for (double t : r->seconds) total += t;
  if (!(total > 0.0) || !std::isfinite(total)) return;
  r->previous = r->start;  // reuses its capacity: no allocation once warm
  const std::vector<std::uint32_t>& old = r->previous;
  const double n = static_cast<double>(old[team]);
  const double maxMove = std::max(1.0, n / 256.0);
  std::size_t u = 0;
  double before = 0.0;  // the time of ranges [0, u)
  for (std::size_t t = 1; t < team; ++t) {
    const double target = total * static_cast<double>(t) / static_cast<double>(team);
    while (u + 1 < team && before + r->seconds[u] < target) before += r->seconds[u++];
    const double width = static_cast<double>(old[u + 1] - old[u]);
    const double into = r->seconds[u] > 0.0 ? std::clamp((target - before) / r->seconds[u], 0.0, 1.0) : 0.5;
    const double balanced = static_cast<double>(old[u]) + into * width;
    const double moved = std::clamp(0.25 * (balanced - static_cast<double>(old[t])), -maxMove, maxMove);
    const double next = std::clamp(std::round(static_cast<double>(old[t]) + moved), static_cast<double>(r->start[t - 1]),
                                   static_cast<double>(old[t + 1]));
    r->start[t] = static_cast<std::uint32_t>(next);
  }
}

// The sweep with the bonds of kind K.
template <class K>
void sweepWith(System& s, std::optional<double> closingKick) {
  const std::size_t n = s.particleCount();
  POLYCRACK_ASSERT(stepWorkspace(s).pairMemory.size() == stepWorkspace(s).candidates.size(), "pair memory not aligned with the candidates");
  POLYCRACK_ASSERT(s.threadCount >= 1, "a System's thread count is at least 1");
  POLYCRACK_ASSERT(s.bonds.lawState.size() == K::kStateColumns * s.bonds.size() &&
                       s.bonds.lawConstants.size() == K::kConstantColumns * s.bonds.size(),
                   "the bonds' state and constants are those of the bond law's kind (addBond)");
  stepWorkspace(s).contacts.particlePairs.resize(stepWorkspace(s).candidates.size());
  std::size_t byClearance = 0, byCircle = 0, byVector = 0, byAxis = 0, clipped = 0, remembered = 0, activePairs = 0;
  int newBreaks = 0;
  int threads = 1;
  const bool kick = closingKick.has_value();
  const double h = closingKick.value_or(0.0);
  [[maybe_unused]] const std::int64_t count = static_cast<std::int64_t>(n);  // read by the pragma alone
#pragma omp parallel if (count >= parallelMinimumItems()) num_threads(s.threadCount) \
    reduction(+ : byClearance, byCircle, byVector, byAxis, clipped, remembered, activePairs, newBreaks)
  {
    const int t = threadNumber(), team = teamSize();
#pragma omp single
    {
      threads = team;
      prepareRanges(&stepWorkspace(s).sweepRanges, n, team);
    }
    const std::uint32_t a = stepWorkspace(s).sweepRanges.start[static_cast<std::size_t>(t)];
    const std::uint32_t b = stepWorkspace(s).sweepRanges.start[static_cast<std::size_t>(t) + 1];
    const double began = wallTime();
    SweepCounts counts;
    std::size_t bodyCursor = firstBodySlotFrom(s, a);
    std::uint32_t deferredEnd = a;
    for (std::uint32_t i = a; i < b; ++i) {
      evaluateRow<K>(s, i, &counts);
      if (a == 0 || partnersFrom(s, i, a)) {
        gatherParticle(s, i, &bodyCursor, &counts);
        if (kick) kickParticle(s, i, h);
      } else {
        deferredEnd = i + 1;
      }
    }
    stepWorkspace(s).sweepRanges.deferredEnd[static_cast<std::size_t>(t)] = deferredEnd;
    stepWorkspace(s).sweepRanges.seconds[static_cast<std::size_t>(t)] = wallTime() - began;
    byClearance += counts.narrowPhase.separatedByClearance;
    byCircle += counts.narrowPhase.separatedByCircle;
    byVector += counts.narrowPhase.separatedByVector;
    byAxis += counts.narrowPhase.separatedByAxis;
    clipped += counts.narrowPhase.clipped;
    remembered += counts.narrowPhase.rememberedCrossings;
    activePairs += counts.activePairs;
    newBreaks += counts.newBreaks;
  }
  // The particles left for after the loop: every pair and bond is evaluated now.
  SweepCounts late;
  for (int t = 1; t < threads; ++t) {
    const std::uint32_t a = stepWorkspace(s).sweepRanges.start[static_cast<std::size_t>(t)];
    std::size_t bodyCursor = firstBodySlotFrom(s, a);
    for (std::uint32_t i = a; i < stepWorkspace(s).sweepRanges.deferredEnd[static_cast<std::size_t>(t)]; ++i) {
      if (partnersFrom(s, i, a)) continue;
      gatherParticle(s, i, &bodyCursor, &late);
      if (kick) kickParticle(s, i, h);
    }
  }
  stepWorkspace(s).sweepRanges.team = threads;
  stepWorkspace(s).narrowPhaseStatistics = {byClearance, byCircle, byVector, byAxis, clipped, remembered};
  stepWorkspace(s).contacts.activeCount = activePairs + late.activePairs;  // the bodies' active slots are added by the caller
  if (newBreaks > 0) recordBreaks(s);
  balanceRanges(&stepWorkspace(s).sweepRanges);
}

}  // namespace

void sweepParticles(System& s, std::optional<double> closingKick) {
  POLYCRACK_ASSERT(stepWorkspace(s).bondIncidence.written.size() == s.bonds.size(), "bond incidence not built for these bonds");
  withBondKind(bondKindOf(s.bondLaw), [&](auto kind) { sweepWith<decltype(kind)>(s, closingKick); });
}

}  // namespace polycrack

// LabTest::saveState / loadState (checkpoints, checkpoint/checkpoint). Saved: the System's
// evolving state (sim/system_state), the series (its channel names and rows), the peak row, the end reason and the
// instability report, the RVE fields of the last row, the three snapshots of the pictures and
// the bodies' work of the kinetic-energy guard. Not saved, because the constructor rebuilds them
// bit for bit from the same parameters and specimen: the parameters, the experiment (its
// bodies' constant data, gauge bands, specimen size), the RVE analysis and its central gauge
// region.
#include <string>

#include "polycrack/core/binary_stream.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/system_state.hpp"

namespace polycrack {
namespace {

constexpr std::uint32_t kTestTag = sectionTag("TEST");

void saveFields(BinaryWriter& out, const RveFields& f) {
  out.array(f.stressXx);
  out.array(f.stressYy);
  out.array(f.stressXy);
  out.array(f.strainXx);
  out.array(f.strainYy);
  out.array(f.strainXy);
  out.array(f.setArea);
  out.array(f.status);
}

// Fields are empty or have one entry per particle.
void loadFields(BinaryReader& in, RveFields* f, std::size_t particles) {
  in.array(&f->stressXx);
  const std::size_t n = f->stressXx.size();
  if (n != 0 && n != particles) in.fail("RVE fields: wrong particle count");
  in.arrayOfSize(&f->stressYy, n, "RVE stress");
  in.arrayOfSize(&f->stressXy, n, "RVE stress");
  in.arrayOfSize(&f->strainXx, n, "RVE strain");
  in.arrayOfSize(&f->strainYy, n, "RVE strain");
  in.arrayOfSize(&f->strainXy, n, "RVE strain");
  in.arrayOfSize(&f->setArea, n, "RVE set area");
  in.arrayOfSize(&f->status, n, "RVE status");
}

void saveSnapshot(BinaryWriter& out, const StateSnapshot& s) {
  out.string(s.label);
  out.i64(s.step);
  out.f64(s.time);
  out.f64(s.load);
  out.array(s.position);
  out.array(s.angle);
  out.array(s.velocity);
  out.array(s.angularVelocity);
  out.array(s.broken);
  out.size(s.bodies.size());
  for (const ConvexPolygon& p : s.bodies) {
    out.u32(static_cast<std::uint32_t>(p.count));
    for (int v = 0; v < p.count; ++v) out.vec2(p[v]);
  }
  saveFields(out, s.fields);
}

// A snapshot is empty (not taken yet) or has one entry per particle and bond.
void loadSnapshot(BinaryReader& in, StateSnapshot* s, std::size_t particles, std::size_t bonds) {
  s->label = in.string();
  s->step = in.i64();
  s->time = in.f64();
  s->load = in.f64();
  in.array(&s->position);
  const std::size_t n = s->position.size();
  if (n != 0 && n != particles) in.fail("snapshot '" + s->label + "': wrong particle count");
  in.arrayOfSize(&s->angle, n, "snapshot angle");
  in.arrayOfSize(&s->velocity, n, "snapshot velocity");
  in.arrayOfSize(&s->angularVelocity, n, "snapshot angular velocity");
  in.arrayOfSize(&s->broken, n == 0 ? 0 : bonds, "snapshot broken flags");
  const std::size_t bodies = in.count(4);
  s->bodies.assign(bodies, ConvexPolygon{});
  for (ConvexPolygon& p : s->bodies) {
    const std::uint32_t count = in.u32();
    if (count > static_cast<std::uint32_t>(kMaxPolygonVertices)) in.fail("snapshot body: too many vertices");
    for (std::uint32_t v = 0; v < count; ++v) p.push(in.vec2());
  }
  loadFields(in, &s->fields, particles);
}

}  // namespace

void LabTest::saveState(BinaryWriter& out) const {
  const std::size_t section = out.beginSection(kTestTag);
  saveSystemState(out, system_);
  series_.save(out);
  out.size(peakRow_);
  out.u32(static_cast<std::uint32_t>(endReason_));
  out.i64(instability_.step);
  out.u32(instability_.particle);
  out.string(instability_.message);
  saveFields(out, fields_);
  saveSnapshot(out, peakSnapshot_);
  saveSnapshot(out, postPeakSnapshot_);
  out.f64(bodyWork_);
  out.endSection(section);
}

void LabTest::loadState(BinaryReader& outer) {
  BinaryReader in = outer.section(kTestTag, "TEST");
  loadSystemState(in, system_);
  const std::size_t particles = system_.particleCount(), bonds = system_.bonds.size();
  series_.load(in);
  peakRow_ = static_cast<std::size_t>(in.u64());
  if (!(peakRow_ == 0 || peakRow_ < series_.rowCount())) in.fail("peak row out of range");
  const std::uint32_t reason = in.u32();
  if (reason > static_cast<std::uint32_t>(EndReason::Separated)) in.fail("unknown end reason");
  endReason_ = static_cast<EndReason>(reason);
  instability_.step = in.i64();
  instability_.particle = in.u32();
  instability_.message = in.string();
  loadFields(in, &fields_, particles);
  loadSnapshot(in, &peakSnapshot_, particles, bonds);
  loadSnapshot(in, &postPeakSnapshot_, particles, bonds);
  bodyWork_ = in.f64();
  in.expectEnd();
}

}  // namespace polycrack

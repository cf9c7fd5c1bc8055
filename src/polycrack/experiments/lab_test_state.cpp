// LabTest::saveState / loadState (checkpoints, checkpoint/checkpoint), one visit of the test's
// state on the archive of core/state_archive.hpp. Saved: the System's
// evolving state (sim/system_state), the series (its channel names and rows), the peak row, the end reason and the
// instability report, the RVE fields of the last row, the three snapshots of the pictures, the
// bodies' work of the kinetic-energy guard, whether the load has peaked and the segment of the
// loading path. Not saved, because the constructor rebuilds them
// bit for bit from the same parameters and specimen: the parameters, the experiment (its
// bodies' constant data, gauge bands, specimen size), the RVE analysis and its central gauge
// region, and the acoustic-emission events (clustered afresh from the saved breaks).
#include <string>
#include <type_traits>

#include "polycrack/core/binary_stream.hpp"
#include "polycrack/core/state_archive.hpp"
#include "polycrack/geometry/polygon_visit.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/system_state.hpp"

namespace polycrack {
namespace {

constexpr std::uint32_t kTestTag = sectionTag("TEST");

// Fields are empty or have one entry per particle.
template <class Archive, class Fields>
void visitFields(Archive& a, Fields& f, std::size_t particles) {
  a.array("RVE stress xx", f.stressXx);
  const std::size_t n = f.stressXx.size();
  if constexpr (Archive::kLoading) {
    if (n != 0 && n != particles) a.fail("RVE fields: wrong particle count");
  }
  a.array("RVE stress yy", f.stressYy, n);
  a.array("RVE stress xy", f.stressXy, n);
  a.array("RVE strain xx", f.strainXx, n);
  a.array("RVE strain yy", f.strainYy, n);
  a.array("RVE strain xy", f.strainXy, n);
  a.array("RVE set area", f.setArea, n);
  a.array("RVE status", f.status, n);
}

// A snapshot is empty (not taken yet) or has one entry per particle and bond.
template <class Archive, class Snapshot>
void visitSnapshot(Archive& a, Snapshot& s, std::size_t particles, std::size_t bonds) {
  a.value("label", s.label);
  a.value("step", s.step);
  a.value("time", s.time);
  a.value("load", s.load);
  a.array("position", s.position);
  const std::size_t n = s.position.size();
  if constexpr (Archive::kLoading) {
    if (n != 0 && n != particles) a.fail("snapshot '" + s.label + "': wrong particle count");
  }
  a.array("snapshot angle", s.angle, n);
  a.array("snapshot velocity", s.velocity, n);
  a.array("snapshot angular velocity", s.angularVelocity, n);
  a.array("snapshot broken flags", s.broken, n == 0 ? 0 : bonds);
  a.records("bodies", s.bodies, 4, Archive::kAnyCount, "",
            [](auto& a, auto& p) { visitPolygon(a, p, "snapshot body: too many vertices"); });
  a.nested("fields", s.fields, [particles](auto& a, auto& f) { visitFields(a, f, particles); });
}

// The test's own state, after the System's: references to its members, const for a save.
template <bool kConst>
struct TestState {
  template <class T>
  using Ref = std::conditional_t<kConst, const T&, T&>;
  Ref<Series> series;
  Ref<std::size_t> peakRow;
  Ref<EndReason> endReason;
  Ref<std::int64_t> instabilityStep;
  Ref<std::uint32_t> instabilityParticle;
  Ref<std::string> instabilityMessage;
  Ref<RveFields> fields;
  Ref<StateSnapshot> peak;
  Ref<StateSnapshot> postPeak;
  Ref<double> bodyWork;
  Ref<std::size_t> pathSegment;
  Ref<bool> peaked;
};

template <class Archive, class State>
void visitTestState(Archive& a, State& t, std::size_t particles, std::size_t bonds, std::size_t pathLength) {
  if constexpr (Archive::kLoading) {
    t.series.load(a.reader());
  } else {
    t.series.save(a.writer());
  }
  a.value("peak row", t.peakRow);
  std::uint32_t reason = static_cast<std::uint32_t>(t.endReason);
  a.value("end reason", reason);
  if constexpr (Archive::kLoading) {
    if (!(t.peakRow == 0 || t.peakRow < t.series.rowCount())) a.fail("peak row out of range");
    if (reason > static_cast<std::uint32_t>(EndReason::NoPeakByMaxStrain)) a.fail("unknown end reason");
    t.endReason = static_cast<EndReason>(reason);
  }
  a.value("instability step", t.instabilityStep);
  a.value("instability particle", t.instabilityParticle);
  a.value("instability message", t.instabilityMessage);
  a.nested("fields", t.fields, [particles](auto& a, auto& f) { visitFields(a, f, particles); });
  a.nested("peak snapshot", t.peak, [&](auto& a, auto& s) { visitSnapshot(a, s, particles, bonds); });
  a.nested("post-peak snapshot", t.postPeak, [&](auto& a, auto& s) { visitSnapshot(a, s, particles, bonds); });
  a.value("body work", t.bodyWork);
  a.value("path segment", t.pathSegment);
  a.value("peaked", t.peaked);
  if constexpr (Archive::kLoading) {
    if (t.pathSegment > pathLength) a.fail("path segment beyond loading.displacement_path");
  }
}

}  // namespace

std::uint64_t LabTest::modelFingerprint() const { return systemFingerprint(system_); }

void LabTest::saveState(BinaryWriter& out) const {
  const std::size_t section = out.beginSection(kTestTag);
  saveSystemState(out, system_);
  SaveArchive archive(&out);
  const TestState<true> state{series_, watch_.peakRow, endReason_, instability_.step, instability_.particle,
                              instability_.message, fields_, peakSnapshot_, postPeakSnapshot_, bodyWork_,
                              pathSegment_, watch_.peaked};
  visitTestState(archive, state, system_.particleCount(), system_.bonds.size(),
                 parameters_.loading.displacementPath.size());
  out.endSection(section);
}

void LabTest::loadState(BinaryReader& outer) {
  BinaryReader in = outer.section(kTestTag, "TEST");
  loadSystemState(in, system_);
  LoadArchive archive(&in);
  TestState<false> state{
      series_, watch_.peakRow, endReason_, instability_.step, instability_.particle, instability_.message,
      fields_, peakSnapshot_, postPeakSnapshot_, bodyWork_, pathSegment_, watch_.peaked};
  visitTestState(archive, state, system_.particleCount(), system_.bonds.size(),
                 parameters_.loading.displacementPath.size());
  in.expectEnd();
  // The events are a function of the breaks: clustered afresh, they are those of the saved run.
  emission_.clear();
  emission_.update(system_.breaks);
}

}  // namespace polycrack

// Cache probe (not a Google Benchmark case): the cube of examples/cube.toml at particle size A,
// WARM steps, then MEASURED steps bracketed by callgrind's instrumentation requests, so that
//   valgrind --tool=callgrind --instr-atstart=no --cache-sim=yes --D1=49152,12,64
//     --LL=2097152,16,64 build-rel/bench/cache_probe 0.0014 100 20      (one command line)
// counts instructions and D1 / "LL" (here: the 2 MiB L2 of one core) misses of the steps alone
// (bench/README.md, "Memory per particle"); --branch-sim=yes adds the mispredicted branches.
// Prints the bytes per particle of the System's arrays (capacity x element size), the narrow
// phase's outcomes (and how many overlapping pairs skip their chain checks next) and the CPU
// time per particle-step of the measured steps.
// usage: cache_probe A WARM MEASURED [PRELOADED]   (run from the repository root)
// PRELOADED: a state file. Without it the steps start from the unloaded specimen, whose bonded
// neighbours all touch along their shared edges (neither separated nor overlapping: every such
// pair goes through the separating vector, the axis test and the clip); with it they start from
// the cube preloaded to 0.4 per mille of platen strain, as the step benchmarks do
// (bench/preloaded_cube.hpp). A missing file is made first, by running the test there natively
// (run the probe once outside valgrind to make it; under valgrind it only restores it).
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/specimen/generator.hpp"
#include "preloaded_cube.hpp"

using namespace polycrack;

namespace {

template <class V>
double bytes(const V& v) { return static_cast<double>(v.capacity() * sizeof(typename V::value_type)); }

double cpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: cache_probe A WARM MEASURED [PRELOADED]\n");
    return 2;
  }
  const std::string a = argv[1];
  const int warm = std::atoi(argv[2]), measured = std::atoi(argv[3]);
  const SimulationParameters p = loadConfig(
      "examples/cube.toml", {"specimen.particle_size=" + a, "output.every=100", "run.max_steps=100000000"});
  LabTest test(p, generateSpecimen(p.specimen));
  if (argc == 5) {
    const std::filesystem::path file = argv[4];
    std::string payload;
    if (!std::filesystem::exists(file)) {
      bench::preload(test);
      encodeCheckpointPayload(test, p, CheckpointRunInfo{}, &payload);
      std::ofstream(file, std::ios::binary).write(payload.data(), static_cast<std::streamsize>(payload.size()));
    } else {
      std::ifstream in(file, std::ios::binary);
      payload.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      try {
        restoreCheckpointPayload(payload, file.string(), test);
      } catch (const CheckpointError& e) {  // e.g. a state made at another particle size
        std::fprintf(stderr, "cache_probe: %s\n", e.what());
        return 2;
      }
    }
  }
  System& s = test.system();
  for (int k = 0; k < warm; ++k) step(s);
  const double n = s.particleCount();
  std::printf("particles %.0f  pairs %zu  bonds %zu  world vertices %zu\n", n, s.workspace().candidates.size(), s.bonds.size(),
              s.worldPolygon.vertexCount());
  std::printf("sizeof: ParticleShape %zu  ContactSlot %zu  PairMemory %zu\n", sizeof(ParticleShape), sizeof(ContactSlot),
              sizeof(PairMemory));
#define POLYCRACK_BYTES(x) std::printf("  %-28s %7.1f B/particle\n", #x, bytes(s.x) / n)
#define POLYCRACK_WORKSPACE_BYTES(x) std::printf("  %-28s %7.1f B/particle\n", #x, bytes(s.workspace().x) / n)
  std::printf("  %-28s %7.1f B/particle\n", "worldPolygon + localPolygon",
              2.0 * (16.0 * static_cast<double>(s.worldPolygon.vertexCount()) + 20.0 * n) / n);
  POLYCRACK_BYTES(shape);
  POLYCRACK_WORKSPACE_BYTES(contacts.particlePairs);
  POLYCRACK_WORKSPACE_BYTES(pairMemory);
  POLYCRACK_WORKSPACE_BYTES(candidates.first);
  POLYCRACK_WORKSPACE_BYTES(neighbours.asSecond);
  POLYCRACK_WORKSPACE_BYTES(neighbours.previousMemory);
  POLYCRACK_BYTES(bonds.restLength);
  POLYCRACK_BYTES(bonds.forceOnFirst);
  POLYCRACK_WORKSPACE_BYTES(bondIncidence.entries);
#undef POLYCRACK_BYTES
#undef POLYCRACK_WORKSPACE_BYTES
  const double c0 = cpuSeconds();
  CALLGRIND_START_INSTRUMENTATION;
  for (int k = 0; k < measured; ++k) step(s);
  CALLGRIND_STOP_INSTRUMENTATION;
  const double c1 = cpuSeconds();
  std::printf("CPU ns per particle-step %.1f  (active contacts %zu)\n", 1e9 * (c1 - c0) / (n * measured),
              s.workspace().contacts.activeCount);
  const NarrowPhaseStatistics& np = s.workspace().narrowPhaseStatistics;
  std::printf("last step's pairs: clearance %zu  circle %zu  separating vector %zu  axis %zu  overlap computed %zu (from the"
              " remembered crossings %zu)\n",
              np.separatedByClearance, np.separatedByCircle, np.separatedByVector, np.separatedByAxis, np.clipped, np.rememberedCrossings);
  // The overlapping pairs whose chain depth holds (contact/pair_memory): the next step checks their
  // remembered crossings without the chain vertices' inside tests.
  std::size_t deepChains = 0, overlapped = 0;
  for (std::size_t k = 0; k < s.workspace().candidates.size(); ++k) {
    const PairMemory& m = s.workspace().pairMemory[k];
    if (!m.overlapped()) continue;
    ++overlapped;
    deepChains += s.workspace().travel.travel[s.workspace().candidates.first[k]] + s.workspace().travel.travel[s.workspace().candidates.second[k]] < m.clearance;
  }
  std::printf("overlapping pairs whose chain depth holds for the next step: %zu of %zu\n", deepChains, overlapped);
  std::printf("check: x_0 = %.17g, upper platen reaction = %.17g\n", s.position[0].x, s.bodies[1].reaction.y);
  return 0;
}

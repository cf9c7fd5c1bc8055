#pragma once
// The ParaView files and pictures of a run directory (names are a contract, issues 3 and 4):
//   vtk/specimen.vtp, vtk/specimen_bars.vtp        the specimen as generated
//   vtk/particles_NNNNNN.vtp, vtk/bars_NNNNNN.vtp  frames, collected over time in vtk/run.pvd
//   pictures/specimen.png                          particles and bars as generated
//   pictures/crack_peak.png, crack_post_peak.png, crack_collapse.png   crack patterns
//   pictures/stress_strain.png, strain_ratio.png, damage.png           plots (scripts/plot_run.py)
// Particle cell fields: velocity [m/s], displacement [m], rotation [rad], damage [-] (broken
// fraction of the particle's bars).
#include <filesystem>
#include <string>
#include <vector>

#include "polycrack/io/pvd_collection.hpp"
#include "polycrack/sim/compression_test.hpp"
#include "polycrack/sim/parameters.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

class RunVisuals {
 public:
  RunVisuals(std::filesystem::path dir, const Specimen& specimen, const SimulationParameters& parameters);

  void writeSpecimen(const System& system);
  // One frame of the current state; `tag` "" numbers the frame by its step.
  void writeFrame(const System& system, double time_s, const std::string& tag);
  // Crack patterns at the peak, in the post-peak branch (if reached) and at the end.
  void writeCrackPictures(const CompressionTest& test);
  // Runs scripts/plot_run.py with /usr/bin/python3; prints a warning (does not fail) when
  // matplotlib is missing.
  void writePlots();

 private:
  void writeCrackPicture(const System& system, const StateSnapshot& snapshot, const std::string& file,
                         const std::string& title);

  std::filesystem::path dir_;
  PvdCollection collection_;
  std::vector<double> barsPerParticle_;
};

// Broken fraction of each particle's bars [-] (0 for a particle without bars).
std::vector<double> particleDamage(const System& system, const std::vector<std::uint8_t>& broken);

}  // namespace polycrack

#pragma once
// The ParaView files and pictures of a run directory (names are a contract, docs/reliability.md):
//   vtk/specimen.vtp                               the specimen as generated (particles + bars)
//   vtk/bodies_initial.vtp                         the rig's bodies as assembled (when it has any)
//   vtk/particles_NNNNNNNNN.vtp, vtk/bars_NNNNNNNNN.vtp, vtk/bodies_NNNNNNNNN.vtp,
//   vtk/cracks_NNNNNNNNN.vtp, vtk/events_NNNNNNNNN.vtp
//                                                  frames (NNNNNNNNN the step, or `final`),
//                                                  collected over time in vtk/run.pvd as parts
//                                                  0, 1, 2, 3 and 4
//   pictures/specimen.png                          particles and bars as generated
//   pictures/crack_peak.png, crack_post_peak.png, crack_collapse.png   crack patterns
//   pictures/sigma_yy_peak.png, sigma_yy_post_peak.png, sigma_yy_collapse.png   RVE stress maps
//   pictures/eps_xx_peak.png, eps_xx_post_peak.png, eps_xx_collapse.png         RVE strain maps
//   pictures/stress_strain.png, strain_ratio.png, damage.png           plots (scripts/plot_run.py)
// Particle cell fields: velocity [m/s], displacement [m], rotation [rad], damage [-] (broken
// fraction of the particle's bars), and the RVE averages of analysis/rve_fields: sigma_xx,
// sigma_yy, sigma_xy [Pa] (tension positive) and eps_xx, eps_yy, eps_xy [-], NaN where a
// particle has no RVE value (its RVE leaves the specimen, or its boundary is open).
// Body cell fields (one polygon per body with a polygon, model/body.hpp): `body` (its index in the
// rig; field data `body_name` holds the names), axial_force [N] (compressive positive),
// reaction [N] (the particles' force on the body), displacement [m] (travel since the start),
// velocity [m/s].
// Crack cell fields (one line per crack face, analysis/crack_faces.hpp, as the face stands at the
// frame; docs/cracks.md): `bond`, `crack_id` (the crack of the frame's own pattern, findCracks:
// ids in birth order, so at the final frame those of cracks.csv; a crack may take another id
// at a later frame when cracks join), opening_m, sliding_m [m], birth_time_s [s], length_m and
// reference_length_m [m]. A frame without broken bonds writes an empty but valid file.
// Event points (the acoustic-emission events known at the frame, reports/emission_report.hpp,
// docs/emission.md): id, time_s, breaks, energy_J, moment_Nm, magnitude, source_type.
// The pictures draw the bodies clipped to the specimen's bounding box enlarged by
// kBodyWindowMargin of its larger side on every side: long platens as bars beside the specimen,
// lateral platens at its sides, a support or a loading nose of up to that size whole.
// The field maps (paper Figs. 6 and 7) draw the particles in their deformed positions, coloured
// by a diverging map centred at 0 (range +- the 98th percentile of |value|, so that a few
// extreme RVEs next to cracks do not wash out the rest), particles without a value in grey.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/formats/pvd_collection.hpp"
#include "polycrack/reports/picture.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// Margin of the pictures' window on the bodies, as a fraction of the specimen's larger side [-].
inline constexpr double kBodyWindowMargin = 0.1;

class RunVisuals {
 public:
  RunVisuals(std::filesystem::path dir, const Specimen& specimen, const SimulationParameters& parameters);

  // vtk/specimen.vtp, vtk/bodies_initial.vtp and pictures/specimen.png.
  void writeSpecimen(const System& system);
  // One frame of the current state and of the events so far; `tag` "" numbers the frame by its step.
  void writeFrame(const System& system, const EventCatalogue& events, double time_s, const std::string& tag);
  // Crack patterns at the peak, in the post-peak branch (if reached) and at the end, then the
  // field maps of the same three states (writeFieldPictures).
  void writeCrackPictures(const LabTest& test);
  // sigma_yy and eps_xx maps at the peak, in the post-peak branch (if reached) and at the end,
  // from the RVE fields the snapshots carry.
  void writeFieldPictures(const LabTest& test);
  // Runs plot_run.py DIR with /usr/bin/python3 (reports/plot_process: no shell); when it fails, prints
  // a warning with the script's own reason (does not fail).
  void writePlots();

  // The frames listed in vtk/run.pvd so far; restoreFrames replaces them and rewrites run.pvd
  // (resume: the list as it was at the checkpoint).
  const std::vector<PvdEntry>& frames() const { return collection_.entries(); }
  void restoreFrames(std::vector<PvdEntry> frames) { collection_.reset(std::move(frames)); }

 private:
  void writeCrackPicture(const System& system, const StateSnapshot& snapshot, const std::string& file,
                         const std::string& title);
  void writeFieldPicture(const System& system, const StateSnapshot& snapshot, const std::string& suffix,
                         const std::string& when);

  std::filesystem::path dir_;
  PvdCollection collection_;
  std::vector<double> barsPerParticle_;
  std::vector<Vec2> outline_;   // the specimen's initial outline, for the RVE analysis
  std::optional<WorldBox> bodyWindow_;  // the pictures' window on the bodies [m]
  double rveRadius_ = 0.0;      // [m]
  double particleSize_ = 0.0;   // the generator's a [m], for the cracks' join tolerance
  RveAnalysis rve_;             // built at the first frame (it needs the System)
  RveFields frameFields_;
};

// The pictures' window on the bodies: the bounding box of the specimen's outline enlarged by
// kBodyWindowMargin of its larger side on every side [m]; none for an empty outline (the bodies
// are then drawn whole).
std::optional<WorldBox> bodyWindowAround(const std::vector<Vec2>& outline);

// Broken fraction of each particle's bars [-] (0 for a particle without bars).
std::vector<double> particleDamage(const System& system, const std::vector<std::uint8_t>& broken);

}  // namespace polycrack

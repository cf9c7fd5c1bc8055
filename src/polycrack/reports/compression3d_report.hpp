#pragma once
// What the run directory of the 3D compression test (experiments3d/compression3d) holds besides
// the series every test writes (reports/run_directory writeSeries):
//   breaks.csv    every broken bond: time_s, x_m, y_m, z_m (the shared face's centroid in the
//                 specimen as generated), load_N (the platens' mean force at its step), step, bond
//   summary.json  makeRunSummary's keys of every test, with the elastic fit of the plane
//                 calibration (studies/calibration fitElastic over 10-40 % of the strength before
//                 the first break): youngs_modulus_Pa, youngs_modulus_platen_Pa,
//                 elastic_strain_ratio, elastic_fit_rows; the specimen's cross-section; the
//                 Brazilian test's: its cylinder's diameter_m and length_m instead (strength_Pa is
//                 its f_ct,sp); the tension test's: the cross-section, height and free_length_m
//                 between the grips, no elastic fit; the bending test's: fracture_energy_J_m2
//                 and fracture_energy_tail_J_m2 (experiments/bending fractureEnergy over b (h -
//                 a0)), ligament_m, span_m, width_m (b) and height_m (strength_Pa is the
//                 flexural strength, cmod_at_peak_m the CMOD at the peak), no elastic fit
//   vtk/          particles_NNNNNN.vtu (the polyhedra as placed, with displacement, velocity,
//                 rotation angle and damage) collected in vtk/run.pvd
// Every file is written to a temporary name and renamed (formats/atomic_file).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/formats/pvd_collection.hpp"
#include "polycrack/reports/run_directory.hpp"

namespace polycrack {

void writeBreaks3D(const std::filesystem::path& file, const Compression3DTest& test);

nlohmann::json makeSummary3D(const Compression3DTest& test, const RunFigures& figures, const nlohmann::json& config);

// The VTK frames of a 3D run, one per call, collected in DIR/vtk/run.pvd: the particles
// (DIR/vtk/particles_NNNNNN.vtu, part 0) and the broken faces (broken_faces_NNNNNN.vtp, part 1).
class Frames3D {
 public:
  explicit Frames3D(std::filesystem::path dir) : dir_(std::move(dir)), pvd_(dir_ / "vtk" / "run.pvd") {}
  void write(const Compression3DTest& test);
  int frames() const { return frames_; }
  // The frames listed in vtk/run.pvd so far (a checkpoint keeps them); restore replaces them
  // (a resume), rewrites run.pvd, and the next frame takes the next number.
  const std::vector<PvdEntry>& entries() const { return pvd_.entries(); }
  void restore(std::vector<PvdEntry> frames) {
    frames_ = static_cast<int>(std::count_if(frames.begin(), frames.end(), [](const PvdEntry& e) { return e.part == 0; }));
    pvd_.reset(std::move(frames));
  }

 private:
  // The broken faces of the frame as polygons (broken_faces_NNNNNN.vtp, part 1 of the frame):
  // each its first cell's copy of the face, moved rigidly with that cell, with its bond, the step
  // that broke it and its area.
  void writeBrokenFaces(const Compression3DTest& test);

  std::filesystem::path dir_;
  PvdCollection pvd_;
  int frames_ = 0;
};

}  // namespace polycrack

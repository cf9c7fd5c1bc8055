#pragma once
// The crack analysis of a run (docs/cracks.md) as outputs: cracks.csv, one row per crack at the
// end, and the crack keys of summary.json. Names are a contract (docs/cracks.md).
#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/analysis/crack_faces.hpp"
#include "polycrack/analysis/cracks.hpp"
#include "polycrack/analysis/failure_mode.hpp"
#include "polycrack/experiments/lab_test.hpp"

namespace polycrack {

struct CrackAnalysis {
  std::vector<CrackFace> faces;
  CrackPattern pattern;
  FailureMode failureMode = FailureMode::None;
};

// The faces of the test's broken bonds as they stand, their cracks (join tolerance from
// specimen.particle_size, load fractions of the peak load_N, the loading axis y) and the failure
// mode (test.kind, the bounding box of the particles' reference polygons, specimen.notch_depth).
CrackAnalysis analyseCracks(const LabTest& test);

// cracks.csv: one row per crack, by id: id, faces, length_m, extent_m, tortuosity,
// orientation_deg, inclination_deg, orientation_coherence, trend_deg, elongation,
// span_along_load_m, span_across_load_m, x_min_m, y_min_m, x_max_m, y_max_m, mean_opening_m,
// max_opening_m, mean_sliding_m, birth_time_s, birth_load_fraction, largest_first_time_s,
// largest_first_load_fraction, largest_since_time_s (docs/cracks.md defines each; nan where a
// value does not exist). Only the header when there are no cracks.
void writeCracks(const std::filesystem::path& file, const CrackAnalysis& analysis);

// crack_faces.csv: one row per face (broken bond), in bond order: bond, crack (its id), first,
// second (the particles), x0_m, y0_m, x1_m, y1_m (the current end points, particle `first` on
// the left of 0 -> 1), length_m, opening_m, sliding_m, birth_time_s, birth_load_N,
// reference_length_m (the face's length at the start, the bond's h: the crack length a break
// adds, for the total crack length against the load). What the crack map, a rose diagram or the
// distance between two runs' patterns (meanFaceDistance) needs from a run directory.
void writeCrackFaces(const std::filesystem::path& file, const CrackAnalysis& analysis);

// crack_faces.csv read back (an ensemble's pattern distances, the foresight's macro-crack label):
// the faces with bond, first, second, start, end, opening, sliding, birth time and load (the
// reference geometry is not in the file: referenceStart/End stay 0), and per face its crack id.
// Throws std::runtime_error when the file is missing or lacks a column.
struct CrackFaceTable {
  std::vector<CrackFace> faces;
  std::vector<std::uint32_t> crack;  // per face
};
CrackFaceTable readCrackFaces(const std::filesystem::path& file);

// The summary keys: cracks (count), largest_crack (its id; null without cracks), crack_length_m (all faces), largest_crack_length_m,
// crack_orientation_deg (the length-weighted axial mean over all faces, [0, 90]; null without
// faces), max_opening_m (the largest face opening; null without faces), failure_mode.
void addCrackSummary(const CrackAnalysis& analysis, nlohmann::json* summary);

}  // namespace polycrack

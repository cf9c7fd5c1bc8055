#include "polycrack/reports/compression3d_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/formats/vtk_polyhedra.hpp"
#include "polycrack/studies/calibration.hpp"

namespace polycrack {
namespace fs = std::filesystem;

void writeBreaks3D(const fs::path& file, const Compression3DTest& test) {
  CsvTable table({"time_s", "x_m", "y_m", "z_m", "load_N", "step", "bond"});
  const FaceBonds& bonds = test.specimen().bonds;
  for (const Break3DRecord& b : test.breaks()) {
    const Vec3 c = bonds.centroid[b.bond];
    const double row[] = {b.time, c.x, c.y, c.z, b.load, static_cast<double>(b.step), static_cast<double>(b.bond)};
    table.addRow(row);
  }
  table.writeAtomically(file);
}

namespace {
nlohmann::json numberOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

// The elastic window of the plane calibration (CalibrationOptions: 10-40 % of the strength).
constexpr double kElasticLow = 0.1, kElasticHigh = 0.4;
}  // namespace

nlohmann::json makeSummary3D(const Compression3DTest& test, const RunFigures& figures, const nlohmann::json& config) {
  nlohmann::json j = makeRunSummary(test, figures, config);
  if (test.brazilian()) {
    // the splitting strength f_ct,sp = 2 P / (pi D L) is strength_Pa
    const Outline3D& outline = test.specimen().outline;
    j["diameter_m"] = outline.hi.x - outline.lo.x;
    j["length_m"] = outline.hi.z - outline.lo.z;
    return j;
  }
  if (test.bending()) {
    // the flexural strength 3 P S / (2 b (h - a0)^2) is strength_Pa, cmod_at_peak_m by its channel
    double tail = 0.0;
    const double energy = test.fractureEnergy(&tail);
    j["fracture_energy_J_m2"] = numberOrNull(energy);
    j["fracture_energy_tail_J_m2"] = numberOrNull(tail);
    j["ligament_m"] = test.ligament();
    j["span_m"] = test.span();
    j["width_m"] = test.beamWidth();
    j["height_m"] = test.specimenHeight();
    return j;
  }
  j["area_m2"] = test.loadedArea();
  j["height_m"] = test.specimenHeight();
  if (test.tension()) {
    j["free_length_m"] = test.freeLength();
    return j;
  }
  ElasticFit fit;
  if (test.hasPeak()) {
    fit = fitElastic(test.series(), test.loadedArea(), test.atPeak(channel::kStress), kElasticLow, kElasticHigh);
  }
  j["youngs_modulus_Pa"] = numberOrNull(fit.youngsModulus);
  j["youngs_modulus_platen_Pa"] = numberOrNull(fit.youngsModulusPlaten);
  j["elastic_strain_ratio"] = numberOrNull(fit.poissonRatio);
  j["elastic_fit_rows"] = fit.rows;
  return j;
}

void Frames3D::write(const Compression3DTest& test) {
  const Specimen3D& specimen = test.specimen();
  const CellComplex& cells = specimen.cells;
  const System3D& s = test.system();
  const std::size_t n = s.particleCount();
  // Every cell's own copy of its vertices, moved rigidly: x + R(q) R(q0)^T (v - x0).
  std::vector<Vec3> points;
  std::vector<std::int32_t> corners(cells.corners.size());
  std::vector<std::int32_t> pointOf(cells.vertices.size(), -1);
  std::vector<std::int32_t> ownerOf(cells.vertices.size(), -1);
  std::vector<double> displacement(3 * n), velocity(3 * n), rotation(n), damage(n);
  for (std::size_t c = 0; c < n; ++c) {
    const Quaternion turn = s.state.orientation[c] * conjugate(test.initialOrientation()[c]);
    const Vec3 x0 = specimen.centroid[c], x = s.state.position[c];
    for (int f = cells.cellFaceBegin[c]; f < cells.cellFaceBegin[c + 1]; ++f) {
      for (int k = cells.faceCornerBegin[f]; k < cells.faceCornerBegin[f + 1]; ++k) {
        const std::int32_t v = cells.corners[static_cast<std::size_t>(k)];
        if (ownerOf[static_cast<std::size_t>(v)] != static_cast<std::int32_t>(c)) {
          ownerOf[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(c);
          pointOf[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(points.size());
          points.push_back(x + rotate(turn, cells.vertices[static_cast<std::size_t>(v)] - x0));
        }
        corners[static_cast<std::size_t>(k)] = pointOf[static_cast<std::size_t>(v)];
      }
    }
    const Vec3 u = x - x0, w = s.state.velocity[c];
    displacement[3 * c] = u.x, displacement[3 * c + 1] = u.y, displacement[3 * c + 2] = u.z;
    velocity[3 * c] = w.x, velocity[3 * c + 1] = w.y, velocity[3 * c + 2] = w.z;
    rotation[c] = 2.0 * std::acos(std::min(1.0, std::abs(turn.w)));
    const std::uint32_t first = s.constants.bondStart[c], last = s.constants.bondStart[c + 1];
    std::uint32_t broken = 0;
    for (std::uint32_t b = first; b < last; ++b) broken += s.state.bondBroken[s.constants.bondOfParticle[b]];
    damage[c] = last > first ? static_cast<double>(broken) / static_cast<double>(last - first) : 0.0;
  }
  const CellField fields[] = {{"displacement", 3, displacement},
                              {"velocity", 3, velocity},
                              {"rotation_rad", 1, rotation},
                              {"damage", 1, damage}};
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06d.vtu", frames_);
  writePolyhedraVtu(dir_ / "vtk" / name, {points, cells.cellFaceBegin, cells.faceCornerBegin, corners}, fields);
  pvd_.add(s.state.time, name);
  writeBrokenFaces(test);
  ++frames_;
}

void Frames3D::writeBrokenFaces(const Compression3DTest& test) {
  const Specimen3D& specimen = test.specimen();
  const CellComplex& cells = specimen.cells;
  const FaceBonds& bonds = specimen.bonds;
  const System3D& s = test.system();
  std::vector<double> breakStep(bonds.size(), -1.0);
  for (const Break3DRecord& b : test.breaks()) breakStep[b.bond] = static_cast<double>(b.step);
  // Each broken face as its first cell's copy, moved rigidly with that cell.
  std::vector<Vec3> points;
  std::vector<std::int32_t> loopBegin{0}, corners;
  std::vector<double> bond, step, area;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (s.state.bondBroken[k] == 0) continue;
    const std::size_t c = static_cast<std::size_t>(bonds.cellA[k]);
    const Quaternion turn = s.state.orientation[c] * conjugate(test.initialOrientation()[c]);
    const Vec3 x0 = specimen.centroid[c], x = s.state.position[c];
    const int face = bonds.faceA[k];
    for (int corner = 0; corner < cells.faceCornerCount(face); ++corner) {
      corners.push_back(static_cast<std::int32_t>(points.size()));
      points.push_back(x + rotate(turn, cells.corner(face, corner) - x0));
    }
    loopBegin.push_back(static_cast<std::int32_t>(corners.size()));
    bond.push_back(static_cast<double>(k));
    step.push_back(breakStep[k]);
    area.push_back(bonds.area[k]);
  }
  const CellField fields[] = {{"bond", 1, bond}, {"break_step", 1, step}, {"area_m2", 1, area}};
  char name[64];
  std::snprintf(name, sizeof name, "broken_faces_%06d.vtp", frames_);
  writePolygonsVtp(dir_ / "vtk" / name, points, loopBegin, corners, fields);
  pvd_.add(s.state.time, name, 1);
}

}  // namespace polycrack

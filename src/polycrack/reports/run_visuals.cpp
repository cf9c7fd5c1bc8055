#include "polycrack/reports/run_visuals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "polycrack/analysis/crack_faces.hpp"
#include "polycrack/analysis/cracks.hpp"
#include "polycrack/reports/emission_report.hpp"
#include "polycrack/reports/picture.hpp"
#include "polycrack/reports/plot_process.hpp"
#include "polycrack/formats/vtk_writer.hpp"

namespace polycrack {
namespace fs = std::filesystem;
namespace {

// World polygons of a state given by positions and angles.
std::vector<ConvexPolygon> placedPolygons(const System& s, const std::vector<Vec2>& position,
                                          const std::vector<double>& angle) {
  std::vector<ConvexPolygon> polygons(s.particleCount());
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    placeShape(s.shape[i], position[i], Rotation::fromAngle(angle[i]), &polygons[i]);
  }
  return polygons;
}

// The bodies with a polygon, one cell each, and their state (run_visuals.hpp).
void writeBodiesFrame(const fs::path& file, const std::vector<Body>& bodies, const VtkOptions& options) {
  std::vector<ConvexPolygon> polygons;
  std::vector<std::int64_t> index;
  std::vector<std::string> names;
  std::vector<double> axialForce, reaction, displacement, velocity;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    if (body.polygon.count < 3) continue;
    polygons.push_back(body.polygon);
    index.push_back(static_cast<std::int64_t>(b));
    names.push_back(body.name);
    axialForce.push_back(body.axialForce());
    reaction.insert(reaction.end(), {body.reaction.x, body.reaction.y});
    displacement.insert(displacement.end(), {body.displacement.x, body.displacement.y});
    velocity.insert(velocity.end(), {body.velocity.x, body.velocity.y});
  }
  const CellField fields[] = {{"axial_force", 1, axialForce}, {"reaction", 2, reaction},
                              {"displacement", 2, displacement}, {"velocity", 2, velocity}};
  writeBodiesVtp(file, polygons, index, names, fields, options);
}

// The crack faces of the current state, one line each, with their crack ids (run_visuals.hpp).
void writeCracksFrame(const fs::path& file, const System& s, double particleSize, const VtkOptions& options) {
  const std::vector<CrackFace> faces = crackFaces(s);
  CrackOptions crackOptions;
  crackOptions.particleSize = particleSize;
  const CrackPattern pattern = findCracks(faces, crackOptions);
  const std::size_t n = faces.size();
  std::vector<Vec2> start(n), end(n);
  std::vector<std::int64_t> bond(n), crack(n);
  std::vector<double> opening(n), sliding(n), birthTime(n), length(n), referenceLength(n);
  for (std::size_t f = 0; f < n; ++f) {
    const CrackFace& face = faces[f];
    start[f] = face.start;
    end[f] = face.end;
    bond[f] = face.bond;
    crack[f] = pattern.crackOfFace[f];
    opening[f] = face.opening;
    sliding[f] = face.sliding;
    birthTime[f] = face.birthTime;
    length[f] = face.length();
    referenceLength[f] = face.referenceLength;
  }
  const CellField fields[] = {{"opening_m", 1, opening},          {"sliding_m", 1, sliding},
                              {"birth_time_s", 1, birthTime},     {"length_m", 1, length},
                              {"reference_length_m", 1, referenceLength}};
  writeCrackFacesVtp(file, start, end, bond, crack, fields, options);
}

// The 98th percentile of |value| over the finite values (0 when there is none): the half range
// of a diverging colour map that a few extreme values next to cracks do not dominate.
double robustMagnitude(const std::vector<double>& values) {
  std::vector<double> magnitudes;
  magnitudes.reserve(values.size());
  for (double v : values) {
    if (std::isfinite(v)) magnitudes.push_back(std::abs(v));
  }
  if (magnitudes.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(0.98 * static_cast<double>(magnitudes.size() - 1));
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(k), magnitudes.end());
  return magnitudes[k];
}

}  // namespace

std::optional<WorldBox> bodyWindowAround(const std::vector<Vec2>& outline) {
  if (outline.empty()) return std::nullopt;
  WorldBox box{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  for (const Vec2& v : outline) {
    box.min = {std::min(box.min.x, v.x), std::min(box.min.y, v.y)};
    box.max = {std::max(box.max.x, v.x), std::max(box.max.y, v.y)};
  }
  const double margin = kBodyWindowMargin * std::max(box.max.x - box.min.x, box.max.y - box.min.y);
  box.min -= Vec2{margin, margin};
  box.max += Vec2{margin, margin};
  return box;
}

std::vector<double> particleDamage(const System& s, const std::vector<std::uint8_t>& broken) {
  std::vector<double> total(s.particleCount(), 0.0), damaged(s.particleCount(), 0.0);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    for (std::uint32_t i : {s.bonds.first[k], s.bonds.second[k]}) {
      total[i] += 1.0;
      damaged[i] += broken[k];
    }
  }
  for (std::size_t i = 0; i < total.size(); ++i) damaged[i] = total[i] > 0.0 ? damaged[i] / total[i] : 0.0;
  return damaged;
}

RunVisuals::RunVisuals(fs::path dir, const Specimen& specimen, const SimulationParameters& parameters)
    : dir_(std::move(dir)),
      collection_(dir_ / "vtk" / "run.pvd"),
      outline_(specimen.outline),
      bodyWindow_(bodyWindowAround(specimen.outline)),
      rveRadius_(rveRadius(parameters)),
      particleSize_(parameters.specimen.particleSize) {}

void RunVisuals::writeSpecimen(const System& s) {
  writeSpecimenVtp(dir_ / "vtk" / "specimen.vtp", s.worldPolygon, s.position, s.bonds.first, s.bonds.second);
  if (!s.bodies.empty()) writeBodiesFrame(dir_ / "vtk" / "bodies_initial.vtp", s.bodies, {});
  const std::vector<ConvexPolygon> bodies = bodyPolygons(s.bodies);
  PictureScene scene;
  scene.title = "specimen: " + std::to_string(s.particleCount()) + " particles, " + std::to_string(s.bonds.size()) +
                " bars";
  scene.polygons = s.worldPolygon;
  scene.centroids = s.position;
  scene.barFirst = s.bonds.first;
  scene.barSecond = s.bonds.second;
  scene.barBroken = s.bonds.broken;
  scene.bodies = bodies;
  scene.bodyWindow = bodyWindow_;
  // With a mesostructure the particles are coloured by phase (0 mortar, 1 aggregate).
  const std::vector<double> phase(s.phase.begin(), s.phase.end());
  if (!phase.empty()) {
    scene.values = phase;
    scene.valueMin = 0.0;
    scene.valueMax = 1.0;
    scene.valueName = "phase: 0 mortar, 1 aggregate";
    scene.valueUnit = "-";
  }
  writePicture(dir_ / "pictures" / "specimen.png", scene);
}

void RunVisuals::writeFrame(const System& s, const EventCatalogue& events, double time_s, const std::string& tag) {
  char name[64];
  if (tag.empty()) std::snprintf(name, sizeof name, "%09lld", static_cast<long long>(s.stepCount));
  else std::snprintf(name, sizeof name, "%s", tag.c_str());
  const std::string particles = std::string("particles_") + name + ".vtp";
  const std::string bars = std::string("bars_") + name + ".vtp";
  const std::string bodies = std::string("bodies_") + name + ".vtp";
  const std::string cracks = std::string("cracks_") + name + ".vtp";
  const std::string eventPoints = std::string("events_") + name + ".vtp";
  const std::uint32_t n = s.particleCount();
  std::vector<double> velocity(2 * n), displacement(2 * n), rotation(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    velocity[2 * i] = s.velocity[i].x;
    velocity[2 * i + 1] = s.velocity[i].y;
    displacement[2 * i] = s.position[i].x - s.initialPosition[i].x;
    displacement[2 * i + 1] = s.position[i].y - s.initialPosition[i].y;
    rotation[i] = s.angle[i];
  }
  const std::vector<double> damage = particleDamage(s, s.bonds.broken);
  if (rve_.particleCount() != n) rve_ = RveAnalysis(s, outline_, rveRadius_);
  rve_.evaluate(s, &frameFields_);
  const RveFields& f = frameFields_;
  std::vector<CellField> fields{{"velocity", 2, velocity}, {"displacement", 2, displacement},
                                {"rotation", 1, rotation}, {"damage", 1, damage},
                                {"sigma_xx", 1, f.stressXx}, {"sigma_yy", 1, f.stressYy},
                                {"sigma_xy", 1, f.stressXy}, {"eps_xx", 1, f.strainXx},
                                {"eps_yy", 1, f.strainYy}, {"eps_xy", 1, f.strainXy}};
  // With a mesostructure, the particles' phase (0 mortar, 1 aggregate) as the last field.
  std::vector<double> phase(s.phase.begin(), s.phase.end());
  if (!phase.empty()) fields.push_back({"phase", 1, phase});
  VtkOptions options;
  options.time_s = time_s;
  writeParticlesVtp(dir_ / "vtk" / particles, s.worldPolygon, fields, options);
  const CellField barFields[] = {{"strain", 1, s.bonds.strain}};
  writeBarsVtp(dir_ / "vtk" / bars, s.position, s.bonds.first, s.bonds.second, s.bonds.broken, barFields, options);
  writeBodiesFrame(dir_ / "vtk" / bodies, s.bodies, options);
  writeCracksFrame(dir_ / "vtk" / cracks, s, particleSize_, options);
  writeEventsVtp(dir_ / "vtk" / eventPoints, events, options);
  collection_.add(time_s, particles, 0);
  collection_.add(time_s, bars, 1);
  collection_.add(time_s, bodies, 2);
  collection_.add(time_s, cracks, 3);
  collection_.add(time_s, eventPoints, 4);
}

void RunVisuals::writeCrackPicture(const System& s, const StateSnapshot& snap, const std::string& file,
                                   const std::string& title) {
  const std::vector<ConvexPolygon> polygons = placedPolygons(s, snap.position, snap.angle);
  const std::vector<double> damage = particleDamage(s, snap.broken);
  PictureScene scene;
  scene.title = title;
  scene.polygons = polygons;
  scene.values = damage;
  scene.valueMin = 0.0;
  scene.valueMax = 1.0;
  scene.valueName = "damage (broken fraction of bars)";
  if (!s.phase.empty()) {
    scene.lighter = s.phase;  // the aggregates (phase 1) lighter
    scene.valueName = "damage (broken fraction of bars); aggregates lighter";
  }
  scene.valueUnit = "-";
  scene.centroids = snap.position;
  scene.barFirst = s.bonds.first;
  scene.barSecond = s.bonds.second;
  scene.barBroken = snap.broken;
  scene.drawIntactBars = false;
  scene.bodies = snap.bodies;
  scene.bodyWindow = bodyWindow_;
  writePicture(dir_ / "pictures" / file, scene);
}

void RunVisuals::writeCrackPictures(const LabTest& test) {
  const System& s = test.system();
  const auto describe = [&](const char* what, const StateSnapshot& snap) {
    char b[200];
    std::size_t broken = 0;
    for (std::uint8_t x : snap.broken) broken += x;
    std::snprintf(b, sizeof b, "%s: load %.1f kN, %zu broken bars, t = %.3g ms", what, snap.load * 1e-3, broken,
                  snap.time * 1e3);
    return std::string(b);
  };
  if (test.peakSnapshot().valid()) writeCrackPicture(s, test.peakSnapshot(), "crack_peak.png", describe("peak", test.peakSnapshot()));
  if (test.postPeakSnapshot().valid()) {
    writeCrackPicture(s, test.postPeakSnapshot(), "crack_post_peak.png", describe("post-peak", test.postPeakSnapshot()));
  }
  const StateSnapshot end = test.snapshot("end");
  writeCrackPicture(s, end, "crack_collapse.png", describe("end", end));
  writeFieldPictures(test);
}

void RunVisuals::writeFieldPicture(const System& s, const StateSnapshot& snap, const std::string& suffix,
                                   const std::string& when) {
  if (snap.fields.size() != s.particleCount()) return;  // a snapshot without RVE fields
  const std::vector<ConvexPolygon> polygons = placedPolygons(s, snap.position, snap.angle);
  std::vector<double> strainPerMille(snap.fields.strainXx.size());
  for (std::size_t i = 0; i < strainPerMille.size(); ++i) strainPerMille[i] = 1e3 * snap.fields.strainXx[i];
  struct Map {
    const char* field;  // file name prefix and title
    const char* name;   // colour bar label
    const char* unit;
    const std::vector<double>* values;
  };
  const Map maps[] = {{"sigma_yy", "sigma_yy", "Pa", &snap.fields.stressYy},
                      {"eps_xx", "eps_xx [per mille]", "-", &strainPerMille}};
  for (const Map& map : maps) {
    char title[200];
    std::snprintf(title, sizeof title, "%s %s: load %.1f kN, t = %.3g ms (RVE r = %.3g mm)", map.field,
                  when.c_str(), snap.load * 1e-3, snap.time * 1e3, rveRadius_ * 1e3);
    PictureScene scene;
    scene.title = title;
    scene.polygons = polygons;
    scene.values = *map.values;
    scene.colormap = Colormap::Diverging;
    const double half = robustMagnitude(*map.values);
    if (half > 0.0) {
      scene.valueMin = -half;
      scene.valueMax = half;
    }
    scene.valueName = map.name;
    scene.valueUnit = map.unit;
    scene.bodies = snap.bodies;
  scene.bodyWindow = bodyWindow_;
    writePicture(dir_ / "pictures" / (std::string(map.field) + "_" + suffix + ".png"), scene);
  }
}

void RunVisuals::writeFieldPictures(const LabTest& test) {
  const System& s = test.system();
  if (test.peakSnapshot().valid()) writeFieldPicture(s, test.peakSnapshot(), "peak", "at the peak");
  if (test.postPeakSnapshot().valid()) writeFieldPicture(s, test.postPeakSnapshot(), "post_peak", "post-peak");
  writeFieldPicture(s, test.snapshot("end"), "collapse", "at the end");
}

void RunVisuals::writePlots() {
  if (const std::optional<std::string> failure = runPlotScript("plot_run.py", dir_)) {
    std::fprintf(stderr, "polycrack: warning: the plots were not drawn: %s\n", failure->c_str());
  }
}

}  // namespace polycrack

#pragma once
// VTK XML PolyData (.vtp) frames for ParaView, from plain arrays (no dependency on the engine):
//  - particles as polygons (one cell per particle) with named cell fields;
//  - bars as lines between particle centroids (one cell per bar) with `broken` and named fields;
//  - the rig's bodies as polygons (one cell per body) with their indices, names and named fields;
//  - crack faces as line segments (one cell per face) with their bond, crack id and named fields.
// Files are written through AtomicFileWriter (never half-written in place).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "polycrack/core/vec2.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry/polygon_list.hpp"

namespace polycrack {

// A named per-cell field, `components` values per cell, interleaved (cell 0: v0 v1 ..., cell 1:
// ...). 1 = scalar; 2 = a 2D vector, written as a 3-component vector with z = 0 so that ParaView's
// vector filters (Glyph) take it; any other count is written as is (e.g. 4 for a 2x2 tensor).
struct CellField {
  std::string_view name;
  int components = 1;
  std::span<const double> values;  // cellCount * components
};

// Ascii: numbers as round-trip exact text (readable, larger). Base64: raw little/big-endian
// (the machine's) Float64/Int64 in base64 with a UInt64 byte-count header (exact, smaller).
enum class VtkEncoding { Ascii, Base64 };

struct VtkOptions {
  VtkEncoding encoding = VtkEncoding::Base64;
  std::optional<double> time_s;  // written as the field data TimeValue [s] when set
};

// One polygon cell per particle, vertices in world coordinates (z = 0) [m].
void writeParticlesVtp(const std::filesystem::path& file, PolygonList polygons,
                       std::span<const CellField> fields, const VtkOptions& options = {});

// One line cell per bar from centroid firstParticle[b] to centroid secondParticle[b]; the points
// are the particle centroids [m]. Cell data: `broken` (UInt8, 0 or 1) and the fields.
void writeBarsVtp(const std::filesystem::path& file, std::span<const Vec2> centroids,
                  std::span<const std::uint32_t> firstParticle, std::span<const std::uint32_t> secondParticle,
                  std::span<const std::uint8_t> broken, std::span<const CellField> fields,
                  const VtkOptions& options = {});

// The rig's bodies (model/body.hpp), one polygon cell each, vertices in world coordinates [m].
// Cell data: `body` (Int64, bodyIndex[c]: the body's index in the rig, so that a body keeps its
// number when one without a polygon is left out) and the fields; field data: `body_name` (a
// String array, names[c] in cell order).
void writeBodiesVtp(const std::filesystem::path& file, PolygonList polygons, std::span<const std::int64_t> bodyIndex,
                    std::span<const std::string> names, std::span<const CellField> fields,
                    const VtkOptions& options = {});

// Crack faces (analysis/crack_faces.hpp), one line cell per face from start[f] to end[f] (its own
// two points, 2f and 2f + 1, z = 0) [m]. Cell data: `bond` (Int64, the broken bond's index),
// `crack_id` (Int64) and the fields. No faces: an empty but valid file (0 points, 0 lines, every
// array present and empty), so that a time series has the part at every frame.
void writeCrackFacesVtp(const std::filesystem::path& file, std::span<const Vec2> start, std::span<const Vec2> end,
                        std::span<const std::int64_t> bond, std::span<const std::int64_t> crackId,
                        std::span<const CellField> fields, const VtkOptions& options = {});

// Points, one vertex cell each (z = 0), with the fields as cell data (one tuple per point).
void writePointsVtp(const std::filesystem::path& file, std::span<const Vec2> points, std::span<const CellField> fields,
                    const VtkOptions& options = {});

// The specimen in one file: the particles as polygons and the bars as lines between the
// particle centroids (points after the polygons' vertices). Cell data, over all cells (VTK
// numbers the lines before the polys): `particle` (the particle index, -1 on bars), `bar_first`
// and `bar_second` (the end particle indices of a bar, -1 on particles).
void writeSpecimenVtp(const std::filesystem::path& file, PolygonList polygons,
                      std::span<const Vec2> centroids, std::span<const std::uint32_t> firstParticle,
                      std::span<const std::uint32_t> secondParticle, const VtkOptions& options = {});

}  // namespace polycrack


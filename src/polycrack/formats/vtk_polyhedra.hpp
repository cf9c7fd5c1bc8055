#pragma once
// VTK XML files of a 3D specimen for ParaView, from plain arrays (no dependency on the engine):
//  - polyhedral particles as an UnstructuredGrid (.vtu) of VTK_POLYHEDRON cells (type 42) with
//    their faces stream, over shared points, with named cell fields;
//  - bonds as a PolyData (.vtp) of lines between 3D points, with named cell fields;
//  - faces (the broken faces of a specimen) as a PolyData (.vtp) of polygons, with named cell
//    fields.
// Written through AtomicFileWriter (never half-written in place), base64 or ascii (VtkOptions).
#include <cstdint>
#include <filesystem>
#include <span>

#include "polycrack/core/vec3.hpp"
#include "polycrack/formats/vtk_writer.hpp"

namespace polycrack {

// Polyhedra over shared points, in compressed rows: cell c's faces are
// cellFaceBegin[c] .. cellFaceBegin[c + 1], face f's loop is corners[faceCornerBegin[f] ..
// faceCornerBegin[f + 1]) (point indices, counter-clockwise seen from outside).
struct PolyhedronCellsView {
  std::span<const Vec3> points;  // [m]
  std::span<const std::int32_t> cellFaceBegin;
  std::span<const std::int32_t> faceCornerBegin;
  std::span<const std::int32_t> corners;
};

inline constexpr std::uint8_t kVtkPolyhedron = 42;

// <UnstructuredGrid>: Points; Cells with connectivity (each cell's distinct points, first use
// order), offsets, types (42), faces (per cell: its face count, then per face its point count and
// point indices) and faceoffsets (end of each cell's entry in faces); CellData with the fields
// (scalars or 3-vectors; `components` other than 2 as given).
void writePolyhedraVtu(const std::filesystem::path& file, const PolyhedronCellsView& cells,
                       std::span<const CellField> fields, const VtkOptions& options = {});

// One line cell per bond from points[first[b]] to points[second[b]] [m], with the fields.
void writeLinesVtp(const std::filesystem::path& file, std::span<const Vec3> points,
                   std::span<const std::int32_t> first, std::span<const std::int32_t> second,
                   std::span<const CellField> fields, const VtkOptions& options = {});

// One polygon cell per loop: loop k is points[corners[loopBegin[k] .. loopBegin[k + 1])] [m]
// (loopBegin has one entry more than there are loops), with the fields.
void writePolygonsVtp(const std::filesystem::path& file, std::span<const Vec3> points,
                      std::span<const std::int32_t> loopBegin, std::span<const std::int32_t> corners,
                      std::span<const CellField> fields, const VtkOptions& options = {});

}  // namespace polycrack

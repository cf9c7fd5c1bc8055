#include "polycrack/formats/vtk_polyhedra.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>
#include <vector>

#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/formats/vtk_data_array.hpp"

namespace polycrack {
namespace {

std::string fileHeader(const char* type) {
  std::string text = std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + type + "\" version=\"1.0\" byte_order=\"";
  text += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  text += std::string("\" header_type=\"UInt64\">\n<") + type + ">\n";
  return text;
}

std::vector<double> flatPoints(std::span<const Vec3> points) {
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for (const Vec3& p : points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  return xyz;
}

// Cell fields; text goes to `out` per megabyte.
void appendFields(std::string& text, AtomicFileWriter& out, std::span<const CellField> fields, std::size_t cellCount,
                  VtkEncoding encoding) {
  text += "<CellData>\n";
  for (const CellField& f : fields) {
    if (f.components < 1 || f.values.size() != cellCount * static_cast<std::size_t>(f.components)) {
      throw std::invalid_argument("VTK field '" + std::string(f.name) + "': " + std::to_string(f.values.size()) +
                                  " values for " + std::to_string(cellCount) + " cells of " +
                                  std::to_string(f.components) + " components");
    }
    appendVtkDataArray<double>(text, f.name, f.components, f.values, encoding);
    if (text.size() > (1u << 20)) {
      out.write(text);
      text.clear();
    }
  }
  text += "</CellData>\n";
}

}  // namespace

void writePolyhedraVtu(const std::filesystem::path& file, const PolyhedronCellsView& cells,
                       std::span<const CellField> fields, const VtkOptions& options) {
  const std::size_t cellCount = cells.cellFaceBegin.empty() ? 0 : cells.cellFaceBegin.size() - 1;
  std::vector<std::int64_t> connectivity, offsets, faces, faceOffsets;
  offsets.reserve(cellCount);
  faceOffsets.reserve(cellCount);
  std::vector<std::int32_t> distinct;
  for (std::size_t c = 0; c < cellCount; ++c) {
    const std::int32_t f0 = cells.cellFaceBegin[c], f1 = cells.cellFaceBegin[c + 1];
    distinct.clear();
    faces.push_back(f1 - f0);
    for (std::int32_t f = f0; f < f1; ++f) {
      const std::int32_t k0 = cells.faceCornerBegin[static_cast<std::size_t>(f)];
      const std::int32_t k1 = cells.faceCornerBegin[static_cast<std::size_t>(f) + 1];
      faces.push_back(k1 - k0);
      for (std::int32_t k = k0; k < k1; ++k) {
        const std::int32_t point = cells.corners[static_cast<std::size_t>(k)];
        if (point < 0 || static_cast<std::size_t>(point) >= cells.points.size()) {
          throw std::invalid_argument("VTK polyhedra: cell " + std::to_string(c) + " names point " +
                                      std::to_string(point) + " beyond the " + std::to_string(cells.points.size()));
        }
        faces.push_back(point);
        if (std::find(distinct.begin(), distinct.end(), point) == distinct.end()) distinct.push_back(point);
      }
    }
    connectivity.insert(connectivity.end(), distinct.begin(), distinct.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    faceOffsets.push_back(static_cast<std::int64_t>(faces.size()));
  }
  const std::vector<std::uint8_t> types(cellCount, kVtkPolyhedron);
  AtomicFileWriter out(file);
  std::string text = fileHeader("UnstructuredGrid");
  text += "<Piece NumberOfPoints=\"" + std::to_string(cells.points.size()) + "\" NumberOfCells=\"" +
          std::to_string(cellCount) + "\">\n<Points>\n";
  appendVtkDataArray<double>(text, "Points", 3, flatPoints(cells.points), options.encoding);
  text += "</Points>\n<Cells>\n";
  appendVtkDataArray<std::int64_t>(text, "connectivity", 1, connectivity, options.encoding);
  appendVtkDataArray<std::int64_t>(text, "offsets", 1, offsets, options.encoding);
  appendVtkDataArray<std::uint8_t>(text, "types", 1, types, options.encoding);
  appendVtkDataArray<std::int64_t>(text, "faces", 1, faces, options.encoding);
  appendVtkDataArray<std::int64_t>(text, "faceoffsets", 1, faceOffsets, options.encoding);
  text += "</Cells>\n";
  appendFields(text, out, fields, cellCount, options.encoding);
  text += "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  out.write(text);
  out.commit();
}

namespace {

enum class PolyDataCells { Lines, Polys };

// A <PolyData> of 3D points and cells of one kind (lines or polygons) in compressed rows: cell k
// is connectivity[offsets[k - 1] .. offsets[k]) (offsets[-1] = 0), with the cell fields.
void writePolyData(const std::filesystem::path& file, std::span<const Vec3> points, PolyDataCells kind,
                   std::span<const std::int64_t> connectivity, std::span<const std::int64_t> offsets,
                   std::span<const CellField> fields, const VtkOptions& options) {
  const std::string cells = std::to_string(offsets.size());
  const bool lines = kind == PolyDataCells::Lines;
  AtomicFileWriter out(file);
  std::string text = fileHeader("PolyData");
  text += "<Piece NumberOfPoints=\"" + std::to_string(points.size()) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
          (lines ? cells : "0") + "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + (lines ? "0" : cells) +
          "\">\n<Points>\n";
  appendVtkDataArray<double>(text, "Points", 3, flatPoints(points), options.encoding);
  text += lines ? "</Points>\n<Lines>\n" : "</Points>\n<Polys>\n";
  appendVtkDataArray<std::int64_t>(text, "connectivity", 1, connectivity, options.encoding);
  appendVtkDataArray<std::int64_t>(text, "offsets", 1, offsets, options.encoding);
  text += lines ? "</Lines>\n" : "</Polys>\n";
  appendFields(text, out, fields, offsets.size(), options.encoding);
  text += "</Piece>\n</PolyData>\n</VTKFile>\n";
  out.write(text);
  out.commit();
}

}  // namespace

void writeLinesVtp(const std::filesystem::path& file, std::span<const Vec3> points, std::span<const std::int32_t> first,
                   std::span<const std::int32_t> second, std::span<const CellField> fields, const VtkOptions& options) {
  const std::size_t lineCount = first.size();
  if (second.size() != lineCount) throw std::invalid_argument("VTK lines: first and second must have one entry per line");
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(2 * lineCount);
  offsets.reserve(lineCount);
  for (std::size_t b = 0; b < lineCount; ++b) {
    for (const std::int32_t end : {first[b], second[b]}) {
      if (end < 0 || static_cast<std::size_t>(end) >= points.size()) {
        throw std::invalid_argument("VTK lines: line " + std::to_string(b) + " names point " + std::to_string(end) +
                                    " beyond the " + std::to_string(points.size()));
      }
      connectivity.push_back(end);
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  writePolyData(file, points, PolyDataCells::Lines, connectivity, offsets, fields, options);
}

void writePolygonsVtp(const std::filesystem::path& file, std::span<const Vec3> points,
                      std::span<const std::int32_t> loopBegin, std::span<const std::int32_t> corners,
                      std::span<const CellField> fields, const VtkOptions& options) {
  if (loopBegin.empty() || loopBegin.front() != 0 || static_cast<std::size_t>(loopBegin.back()) != corners.size()) {
    throw std::invalid_argument("VTK polygons: loopBegin must run from 0 to the corner count");
  }
  const std::size_t polygonCount = loopBegin.size() - 1;
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(corners.size());
  offsets.reserve(polygonCount);
  for (std::size_t k = 0; k < polygonCount; ++k) {
    if (loopBegin[k + 1] - loopBegin[k] < 3) {
      throw std::invalid_argument("VTK polygons: polygon " + std::to_string(k) + " has fewer than 3 corners");
    }
    for (std::int32_t c = loopBegin[k]; c < loopBegin[k + 1]; ++c) {
      const std::int32_t point = corners[static_cast<std::size_t>(c)];
      if (point < 0 || static_cast<std::size_t>(point) >= points.size()) {
        throw std::invalid_argument("VTK polygons: polygon " + std::to_string(k) + " names point " +
                                    std::to_string(point) + " beyond the " + std::to_string(points.size()));
      }
      connectivity.push_back(point);
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  writePolyData(file, points, PolyDataCells::Polys, connectivity, offsets, fields, options);
}

}  // namespace polycrack

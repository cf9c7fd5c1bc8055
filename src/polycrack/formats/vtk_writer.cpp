// VTK XML PolyData writer (vtk_writer.hpp). File layout (VTK "XML file formats"):
//   <VTKFile type="PolyData" version="1.0" byte_order=".." header_type="UInt64">
//    <PolyData> [<FieldData> TimeValue, String arrays </FieldData>]
//     <Piece NumberOfPoints NumberOfVerts NumberOfLines NumberOfStrips=0 NumberOfPolys>
//      <Points> Float64 x 3 </Points>
//      <Verts>, <Lines> or <Polys>: Int64 connectivity (point indices), Int64 offsets (end of each cell)
//      <CellData> one DataArray per field </CellData>
// Inline binary = base64 of (UInt64 byte count, raw values), encoded as one stream. A String array
// (field data only) is written as ascii: every string as its bytes in decimal, each followed by
// 0, as VTK's own XML writer does (vtkXMLWriter, vtkStringArray).
#include "polycrack/formats/vtk_writer.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/formats/vtk_data_array.hpp"

namespace polycrack {

std::string vtkXmlEscaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

struct StringField {
  std::string_view name;
  std::span<const std::string> values;
};

// Streams one .vtp file into an AtomicFileWriter, flushing its text buffer per megabyte.
class VtpStream {
 public:
  VtpStream(const std::filesystem::path& file, const VtkOptions& options) : out_(file), options_(options) {}

  // `strings`: named String arrays of the field data, after TimeValue.
  void begin(std::size_t points, std::size_t lines, std::size_t polys, std::span<const StringField> strings = {},
             std::size_t verts = 0) {
    text_ += "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"";
    text_ += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    text_ += "\" header_type=\"UInt64\">\n<PolyData>\n";
    if (options_.time_s || !strings.empty()) {
      text_ += "<FieldData>\n";
      if (options_.time_s) {
        const double time[1] = {*options_.time_s};
        dataArray<double>("TimeValue", 1, time, " NumberOfTuples=\"1\"");
      }
      for (const StringField& f : strings) stringArray(f);
      text_ += "</FieldData>\n";
    }
    text_ += "<Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfVerts=\"" + std::to_string(verts) +
             "\" NumberOfLines=\"" +
             std::to_string(lines) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(polys) + "\">\n";
  }

  void points(std::span<const double> xyz) {
    text_ += "<Points>\n";
    dataArray<double>("Points", 3, xyz);
    text_ += "</Points>\n";
  }

  // `section` is "Verts", "Lines" or "Polys".
  void cells(const char* section, std::span<const std::int64_t> connectivity, std::span<const std::int64_t> offsets) {
    text_ += std::string("<") + section + ">\n";
    dataArray<std::int64_t>("connectivity", 1, connectivity);
    dataArray<std::int64_t>("offsets", 1, offsets);
    text_ += std::string("</") + section + ">\n";
  }

  void beginCellData() { text_ += "<CellData>\n"; }
  void endCellData() { text_ += "</CellData>\n"; }

  void field(const CellField& f, std::size_t cellCount) {
    if (f.components < 1 || f.values.size() != cellCount * static_cast<std::size_t>(f.components)) {
      throw std::invalid_argument("VTK field '" + std::string(f.name) + "': " + std::to_string(f.values.size()) +
                                  " values for " + std::to_string(cellCount) + " cells of " +
                                  std::to_string(f.components) + " components");
    }
    if (f.components != 2) {
      dataArray<double>(f.name, f.components, f.values);
      return;
    }
    std::vector<double> padded(3 * cellCount, 0.0);  // (x, y) -> (x, y, 0)
    for (std::size_t c = 0; c < cellCount; ++c) {
      padded[3 * c] = f.values[2 * c];
      padded[3 * c + 1] = f.values[2 * c + 1];
    }
    dataArray<double>(f.name, 3, padded);
  }

  template <class T>
  void dataArray(std::string_view name, int components, std::span<const T> values, const char* extra = "") {
    appendVtkDataArray(text_, name, components, values, options_.encoding, extra);
    if (text_.size() > (1u << 20)) flush();
  }

  void stringArray(const StringField& f) {
    text_ += "<Array type=\"String\" Name=\"" + vtkXmlEscaped(f.name) + "\" NumberOfTuples=\"" +
             std::to_string(f.values.size()) + "\" format=\"ascii\">\n";
    for (const std::string& value : f.values) {
      for (char c : value) text_ += std::to_string(static_cast<unsigned char>(c)) + ' ';
      text_ += "0\n";
    }
    text_ += "</Array>\n";
  }

  void finish() {
    text_ += "</Piece>\n</PolyData>\n</VTKFile>\n";
    flush();
    out_.commit();
  }

 private:
  void flush() {
    out_.write(text_);
    text_.clear();
  }

  AtomicFileWriter out_;
  VtkOptions options_;
  std::string text_;
};

// Points (every polygon's vertices, z = 0) and the polygon cells over them.
void polygonCells(PolygonList polygons, std::vector<double>* xyz, std::vector<std::int64_t>* connectivity,
                  std::vector<std::int64_t>* offsets) {
  offsets->reserve(polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const PolygonView polygon = polygons[i];
    for (int v = 0; v < polygon.count; ++v) {
      connectivity->push_back(static_cast<std::int64_t>(xyz->size() / 3));
      xyz->insert(xyz->end(), {polygon[v].x, polygon[v].y, 0.0});
    }
    offsets->push_back(static_cast<std::int64_t>(connectivity->size()));
  }
}

}  // namespace

void writeParticlesVtp(const std::filesystem::path& file, PolygonList polygons,
                       std::span<const CellField> fields, const VtkOptions& options) {
  std::vector<double> xyz;
  std::vector<std::int64_t> connectivity, offsets;
  polygonCells(polygons, &xyz, &connectivity, &offsets);
  VtpStream out(file, options);
  out.begin(xyz.size() / 3, 0, polygons.size());
  out.points(xyz);
  out.cells("Polys", connectivity, offsets);
  out.beginCellData();
  for (const CellField& field : fields) out.field(field, polygons.size());
  out.endCellData();
  out.finish();
}

void writeBarsVtp(const std::filesystem::path& file, std::span<const Vec2> centroids,
                  std::span<const std::uint32_t> firstParticle, std::span<const std::uint32_t> secondParticle,
                  std::span<const std::uint8_t> broken, std::span<const CellField> fields, const VtkOptions& options) {
  const std::size_t barCount = firstParticle.size();
  if (secondParticle.size() != barCount || broken.size() != barCount) {
    throw std::invalid_argument("VTK bars: first, second and broken must have one entry per bar");
  }
  std::vector<double> xyz;
  xyz.reserve(3 * centroids.size());
  for (Vec2 c : centroids) xyz.insert(xyz.end(), {c.x, c.y, 0.0});
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(2 * barCount);
  offsets.reserve(barCount);
  for (std::size_t b = 0; b < barCount; ++b) {
    if (firstParticle[b] >= centroids.size() || secondParticle[b] >= centroids.size()) {
      throw std::invalid_argument("VTK bars: bar " + std::to_string(b) + " joins a particle beyond the " +
                                  std::to_string(centroids.size()) + " centroids");
    }
    connectivity.push_back(firstParticle[b]);
    connectivity.push_back(secondParticle[b]);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  VtpStream out(file, options);
  out.begin(centroids.size(), barCount, 0);
  out.points(xyz);
  out.cells("Lines", connectivity, offsets);
  out.beginCellData();
  out.dataArray<std::uint8_t>("broken", 1, broken);
  for (const CellField& field : fields) out.field(field, barCount);
  out.endCellData();
  out.finish();
}

void writeBodiesVtp(const std::filesystem::path& file, PolygonList polygons, std::span<const std::int64_t> bodyIndex,
                    std::span<const std::string> names, std::span<const CellField> fields, const VtkOptions& options) {
  if (bodyIndex.size() != polygons.size() || names.size() != polygons.size()) {
    throw std::invalid_argument("VTK bodies: one index and one name per polygon are needed");
  }
  std::vector<double> xyz;
  std::vector<std::int64_t> connectivity, offsets;
  polygonCells(polygons, &xyz, &connectivity, &offsets);
  const StringField strings[] = {{"body_name", names}};
  VtpStream out(file, options);
  out.begin(xyz.size() / 3, 0, polygons.size(), strings);
  out.points(xyz);
  out.cells("Polys", connectivity, offsets);
  out.beginCellData();
  out.dataArray<std::int64_t>("body", 1, bodyIndex);
  for (const CellField& field : fields) out.field(field, polygons.size());
  out.endCellData();
  out.finish();
}

void writeCrackFacesVtp(const std::filesystem::path& file, std::span<const Vec2> start, std::span<const Vec2> end,
                        std::span<const std::int64_t> bond, std::span<const std::int64_t> crackId,
                        std::span<const CellField> fields, const VtkOptions& options) {
  const std::size_t faceCount = start.size();
  if (end.size() != faceCount || bond.size() != faceCount || crackId.size() != faceCount) {
    throw std::invalid_argument("VTK crack faces: start, end, bond and crack id must have one entry per face");
  }
  std::vector<double> xyz;
  xyz.reserve(6 * faceCount);
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(2 * faceCount);
  offsets.reserve(faceCount);
  for (std::size_t f = 0; f < faceCount; ++f) {
    xyz.insert(xyz.end(), {start[f].x, start[f].y, 0.0, end[f].x, end[f].y, 0.0});
    connectivity.push_back(static_cast<std::int64_t>(2 * f));
    connectivity.push_back(static_cast<std::int64_t>(2 * f + 1));
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  VtpStream out(file, options);
  out.begin(2 * faceCount, faceCount, 0);
  out.points(xyz);
  out.cells("Lines", connectivity, offsets);
  out.beginCellData();
  out.dataArray<std::int64_t>("bond", 1, bond);
  out.dataArray<std::int64_t>("crack_id", 1, crackId);
  for (const CellField& field : fields) out.field(field, faceCount);
  out.endCellData();
  out.finish();
}

void writePointsVtp(const std::filesystem::path& file, std::span<const Vec2> points, std::span<const CellField> fields,
                    const VtkOptions& options) {
  const std::size_t count = points.size();
  std::vector<double> xyz;
  xyz.reserve(3 * count);
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(count);
  offsets.reserve(count);
  for (std::size_t p = 0; p < count; ++p) {
    xyz.insert(xyz.end(), {points[p].x, points[p].y, 0.0});
    connectivity.push_back(static_cast<std::int64_t>(p));
    offsets.push_back(static_cast<std::int64_t>(p + 1));
  }
  VtpStream out(file, options);
  out.begin(count, 0, 0, {}, count);
  out.points(xyz);
  out.cells("Verts", connectivity, offsets);
  out.beginCellData();
  for (const CellField& field : fields) out.field(field, count);
  out.endCellData();
  out.finish();
}

void writeSpecimenVtp(const std::filesystem::path& file, PolygonList polygons,
                      std::span<const Vec2> centroids, std::span<const std::uint32_t> firstParticle,
                      std::span<const std::uint32_t> secondParticle, const VtkOptions& options) {
  const std::size_t particleCount = polygons.size(), barCount = firstParticle.size();
  if (centroids.size() != particleCount || secondParticle.size() != barCount) {
    throw std::invalid_argument("VTK specimen: one centroid per polygon and two ends per bar are needed");
  }
  // Points: every polygon's vertices, then the centroids (the bar ends).
  std::vector<double> xyz;
  std::vector<std::int64_t> polyConnectivity, polyOffsets, lineConnectivity, lineOffsets;
  polygonCells(polygons, &xyz, &polyConnectivity, &polyOffsets);
  const auto firstCentroid = static_cast<std::int64_t>(xyz.size() / 3);
  for (Vec2 c : centroids) xyz.insert(xyz.end(), {c.x, c.y, 0.0});
  // Cell order of VTK PolyData: lines (the bars) before polys (the particles).
  std::vector<std::int64_t> particle(barCount + particleCount, -1), barFirst(barCount + particleCount, -1),
      barSecond(barCount + particleCount, -1);
  for (std::size_t b = 0; b < barCount; ++b) {
    if (firstParticle[b] >= particleCount || secondParticle[b] >= particleCount) {
      throw std::invalid_argument("VTK specimen: bar " + std::to_string(b) + " joins a particle beyond the " +
                                  std::to_string(particleCount) + " particles");
    }
    lineConnectivity.push_back(firstCentroid + firstParticle[b]);
    lineConnectivity.push_back(firstCentroid + secondParticle[b]);
    lineOffsets.push_back(static_cast<std::int64_t>(lineConnectivity.size()));
    barFirst[b] = firstParticle[b];
    barSecond[b] = secondParticle[b];
  }
  for (std::size_t i = 0; i < particleCount; ++i) particle[barCount + i] = static_cast<std::int64_t>(i);
  VtpStream out(file, options);
  out.begin(xyz.size() / 3, barCount, particleCount);
  out.points(xyz);
  out.cells("Lines", lineConnectivity, lineOffsets);
  out.cells("Polys", polyConnectivity, polyOffsets);
  out.beginCellData();
  out.dataArray<std::int64_t>("particle", 1, particle);
  out.dataArray<std::int64_t>("bar_first", 1, barFirst);
  out.dataArray<std::int64_t>("bar_second", 1, barSecond);
  out.endCellData();
  out.finish();
}

}  // namespace polycrack

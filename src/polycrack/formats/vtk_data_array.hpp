#pragma once
// One VTK XML DataArray element as text (ascii: round-trip exact numbers; binary: base64 of a
// UInt64 byte count and the raw values), shared by the PolyData (vtk_writer) and the
// UnstructuredGrid (vtk_polyhedra) writers.
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "polycrack/formats/base64.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/formats/vtk_writer.hpp"

namespace polycrack {

std::string vtkXmlEscaped(std::string_view text);

template <class T>
const char* vtkTypeName() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  else return "UInt8";
}

template <class T>
void appendVtkDataArray(std::string& text, std::string_view name, int components, std::span<const T> values,
                        VtkEncoding encoding, const char* extra = "") {
  const bool ascii = encoding == VtkEncoding::Ascii;
  text += std::string("<DataArray type=\"") + vtkTypeName<T>() + "\" Name=\"" + vtkXmlEscaped(name) +
          "\" NumberOfComponents=\"" + std::to_string(components) + "\"" + extra + " format=\"" +
          (ascii ? "ascii" : "binary") + "\">\n";
  if (ascii) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if constexpr (std::is_same_v<T, double>) appendRoundTrip(text, values[i]);
      else text += std::to_string(static_cast<long long>(values[i]));
      text += (i + 1) % 12 == 0 || i + 1 == values.size() ? '\n' : ' ';
    }
  } else {
    const std::uint64_t byteCount = values.size() * sizeof(T);
    std::vector<unsigned char> bytes(sizeof byteCount + byteCount);
    std::memcpy(bytes.data(), &byteCount, sizeof byteCount);
    if (byteCount > 0) std::memcpy(bytes.data() + sizeof byteCount, values.data(), byteCount);
    appendBase64(text, bytes);
    text += '\n';
  }
  text += "</DataArray>\n";
}

}  // namespace polycrack

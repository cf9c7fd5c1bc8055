#include "polycrack/formats/pvd_collection.hpp"

#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/formats/number_format.hpp"

namespace polycrack {
namespace {

std::string attributeEscaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

void writePvdFile(const std::filesystem::path& pvdFile, std::span<const PvdEntry> entries) {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const PvdEntry& entry : entries) {
    text += "  <DataSet timestep=\"";
    appendRoundTrip(text, entry.time_s);
    text += "\" group=\"\" part=\"" + std::to_string(entry.part) + "\" file=\"" + attributeEscaped(entry.file) + "\"/>\n";
  }
  text += "</Collection>\n</VTKFile>\n";
  writeFileAtomically(pvdFile, text);
}

void PvdCollection::add(double time_s, std::string relativeFile, int part) {
  entries_.push_back({time_s, std::move(relativeFile), part});
  writePvdFile(path_, entries_);
}

void PvdCollection::reset(std::vector<PvdEntry> entries) {
  entries_ = std::move(entries);
  writePvdFile(path_, entries_);
}

}  // namespace polycrack

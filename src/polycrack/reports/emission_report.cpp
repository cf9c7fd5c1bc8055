#include "polycrack/reports/emission_report.hpp"

#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/formats/number_format.hpp"

namespace polycrack {

std::string eventsCsvText(const EventCatalogue& catalogue) {
  std::string out = "id,time_s,x_m,y_m,breaks,energy_J,moment_Nm,magnitude,source_type,load_N\n";
  const std::vector<EmissionEvent>& events = catalogue.events();
  out.reserve(out.size() + 160 * events.size());
  for (std::size_t e = 0; e < events.size(); ++e) {
    const EmissionEvent& event = events[e];
    const Vec2 at = event.location();
    const double m0 = event.scalarMoment();
    appendRoundTrip(out, static_cast<double>(e));
    appendColumns(out, {event.time, at.x, at.y, static_cast<double>(event.breaks), event.energy, m0, momentMagnitude(m0)});
    out += ',';
    out += sourceTypeName(sourceType(event.moment));
    out += ',';
    appendRoundTrip(out, event.load);
    out += '\n';
  }
  return out;
}

void writeEvents(const std::filesystem::path& file, const EventCatalogue& catalogue) {
  writeFileAtomically(file, eventsCsvText(catalogue));
}

void writeEventsVtp(const std::filesystem::path& file, const EventCatalogue& catalogue, const VtkOptions& options) {
  const std::vector<EmissionEvent>& events = catalogue.events();
  const std::size_t n = events.size();
  std::vector<Vec2> at(n);
  std::vector<double> id(n), time(n), breaks(n), energy(n), moment(n), magnitude(n), type(n);
  for (std::size_t e = 0; e < n; ++e) {
    const EmissionEvent& event = events[e];
    at[e] = event.location();
    id[e] = static_cast<double>(e);
    time[e] = event.time;
    breaks[e] = static_cast<double>(event.breaks);
    energy[e] = event.energy;
    moment[e] = event.scalarMoment();
    magnitude[e] = momentMagnitude(moment[e]);
    type[e] = static_cast<double>(sourceType(event.moment));
  }
  const CellField fields[] = {{"id", 1, id},           {"time_s", 1, time},         {"breaks", 1, breaks},
                              {"energy_J", 1, energy}, {"moment_Nm", 1, moment},   {"magnitude", 1, magnitude},
                              {"source_type", 1, type}};
  writePointsVtp(file, at, fields, options);
}

}  // namespace polycrack

#pragma once
// The acoustic-emission catalogue of a run directory (docs/emission.md; names are a contract):
//   DIR/events.csv   one row per event (analysis/emission): id, time_s, x_m, y_m, breaks,
//                    energy_J, moment_Nm, magnitude, source_type, load_N
//   vtk/events_NNNNNNNNN.vtp   the events known at a frame as points (part 4 of vtk/run.pvd)
#include <filesystem>
#include <string>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/formats/vtk_writer.hpp"

namespace polycrack {

// The columns of events.csv, all numbers but source_type (tensile, mixed or shear); magnitude is
// nan for an event of zero moment. Events in the order of their first break (id 0, 1, ...).
std::string eventsCsvText(const EventCatalogue& catalogue);
void writeEvents(const std::filesystem::path& file, const EventCatalogue& catalogue);

// The events as vertices at their locations, cell data: id, time_s, breaks, energy_J,
// moment_Nm, magnitude, source_type (0 tensile, 1 mixed, 2 shear).
void writeEventsVtp(const std::filesystem::path& file, const EventCatalogue& catalogue, const VtkOptions& options);

}  // namespace polycrack

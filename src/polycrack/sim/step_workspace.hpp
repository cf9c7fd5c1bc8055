#pragma once
// sim/'s write access to the step's workspace (model/system.hpp, StepWorkspace): the neighbour
// list, the candidates and their pair memory, the contact slots, the bodies' reach, the bond
// incidence, the sweep's ranges. Only sim/ (and the tests that build a scene slot by slot)
// include this header; unit.Layers checks it. Everyone else reads System::workspace().
#include "polycrack/model/system.hpp"

namespace polycrack {

inline StepWorkspace& stepWorkspace(System& system) { return system.workspace_; }
inline const StepWorkspace& stepWorkspace(const System& system) { return system.workspace(); }

}  // namespace polycrack

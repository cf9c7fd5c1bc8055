// The layers of src/polycrack as the build enforces them: docs/architecture.md's table of folders
// says which folder rests on which; a file of folder Y may include (#include "polycrack/X/...")
// its own folder and every folder that Y rests on, directly or through others. The map is read
// from the doc itself, so the doc and the code cannot disagree: an include that points up (or
// sideways, to a folder Y does not rest on), a folder missing from the map, a map with a cycle
// or an include that is not of the form "polycrack/X/..." fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Folder -> the folders it rests on (directly), from the table whose header row starts with
// "| folder | rests on |". Names are the backticked words of a cell, without their trailing '/'.
struct LayerMap {
  std::map<std::string, std::vector<std::string>> restsOn;
  std::vector<std::string> problems;  // a row the test cannot read
};

std::vector<std::string> backticked(const std::string& cell) {
  std::vector<std::string> names;
  std::size_t open = cell.find('`');
  while (open != std::string::npos) {
    const std::size_t close = cell.find('`', open + 1);
    if (close == std::string::npos) break;
    std::string name = cell.substr(open + 1, close - open - 1);
    if (!name.empty() && name.back() == '/') name.pop_back();
    if (!name.empty()) names.push_back(name);
    open = cell.find('`', close + 1);
  }
  return names;
}

// The quoted path of an `#include "..."` line (spaces allowed around '#'), or nothing for any
// other line (angle-bracket includes among them).
std::optional<std::string> quotedInclude(const std::string& line) {
  std::size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return std::nullopt;
  at = line.find_first_not_of(" \t", at + 1);
  const std::string keyword = "include";
  if (at == std::string::npos || line.compare(at, keyword.size(), keyword) != 0) return std::nullopt;
  at = line.find_first_not_of(" \t", at + keyword.size());
  if (at == std::string::npos || line[at] != '"') return std::nullopt;
  const std::size_t close = line.find('"', at + 1);
  if (close == std::string::npos) return std::nullopt;
  return line.substr(at + 1, close - at - 1);
}

// The folder of "polycrack/<folder>/<file>", or nothing when the path has another form.
std::optional<std::string> polycrackFolder(const std::string& path) {
  const std::string root = "polycrack/";
  if (path.compare(0, root.size(), root) != 0) return std::nullopt;
  const std::size_t slash = path.find('/', root.size());
  if (slash == std::string::npos || slash == root.size() || slash + 1 == path.size()) return std::nullopt;
  return path.substr(root.size(), slash - root.size());
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row);
  std::string cell;
  std::getline(in, cell, '|');  // before the first '|'
  while (std::getline(in, cell, '|')) out.push_back(cell);
  return out;
}

LayerMap readLayerMap(std::istream& doc) {
  LayerMap map;
  std::string line;
  bool inTable = false;
  while (std::getline(doc, line)) {
    if (!inTable) {
      inTable = line.rfind("| folder | rests on |", 0) == 0;
      if (inTable) std::getline(doc, line);  // the |---| row
      continue;
    }
    if (line.empty() || line[0] != '|') break;
    const std::vector<std::string> c = cells(line);
    const std::vector<std::string> folder = c.empty() ? std::vector<std::string>{} : backticked(c[0]);
    if (c.size() < 2 || folder.size() != 1) {
      map.problems.push_back("unreadable row: " + line);
      continue;
    }
    map.restsOn[folder[0]] = backticked(c[1]);
  }
  return map;
}

// Every folder that `folder` may include: the transitive closure of rests-on. `cycle` is set when
// the walk meets `folder` itself.
std::set<std::string> reachable(const LayerMap& map, const std::string& folder, bool* cycle) {
  std::set<std::string> seen;
  std::vector<std::string> todo{folder};
  while (!todo.empty()) {
    const std::string f = todo.back();
    todo.pop_back();
    const auto it = map.restsOn.find(f);
    if (it == map.restsOn.end()) continue;
    for (const std::string& below : it->second) {
      if (below == folder) *cycle = true;
      if (seen.insert(below).second) todo.push_back(below);
    }
  }
  return seen;
}

// The problems of the map alone: a name it rests on that has no row, a cycle.
std::vector<std::string> mapProblems(const LayerMap& map) {
  std::vector<std::string> problems = map.problems;
  for (const auto& [folder, below] : map.restsOn) {
    for (const std::string& b : below) {
      if (map.restsOn.count(b) == 0) problems.push_back(folder + " rests on " + b + ", which has no row");
    }
    bool cycle = false;
    reachable(map, folder, &cycle);
    if (cycle) problems.push_back(folder + " rests on itself through others (a cycle)");
  }
  return problems;
}

// Headers that only their own folder includes: sim/'s write access to the step's workspace
// (everyone else reads it through System::workspace(), model/system.hpp).
const std::set<std::string> kFolderPrivateHeaders = {"polycrack/sim/step_workspace.hpp"};

// The includes of one file of folder `folder` that the map does not allow; `name` is the file in
// the messages.
std::vector<std::string> includeProblems(const LayerMap& map, const std::string& folder, const std::string& name,
                                         std::istream& source) {
  std::vector<std::string> problems;
  bool cycle = false;
  const std::set<std::string> allowed = reachable(map, folder, &cycle);
  std::string line;
  for (int number = 1; std::getline(source, line); ++number) {
    const std::optional<std::string> included = quotedInclude(line);
    if (!included) continue;
    const std::string& path = *included;
    const std::string at = name + ":" + std::to_string(number) + ": ";
    const std::optional<std::string> folderOfPath = polycrackFolder(path);
    if (!folderOfPath) {
      problems.push_back(at + "\"" + path + "\" is not of the form \"polycrack/<folder>/...\"");
      continue;
    }
    const std::string& target = *folderOfPath;
    if (target != folder && kFolderPrivateHeaders.count(path) > 0) {
      problems.push_back(at + folder + "/ includes " + path + ", which only " + target + "/ includes");
      continue;
    }
    if (target == folder || allowed.count(target) > 0) continue;
    std::string below;
    for (const std::string& b : allowed) below += (below.empty() ? "" : ", ") + b;
    problems.push_back(at + folder + "/ includes " + path + ", but " + folder + "/ rests on " +
                       (below.empty() ? std::string("nothing") : below) + " (docs/architecture.md)");
  }
  return problems;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

const fs::path kSourceDir = fs::path(POLYCRACK_SOURCE_DIR);

LayerMap documentedMap() {
  std::ifstream doc(kSourceDir / "docs" / "architecture.md");
  EXPECT_TRUE(doc.good()) << "docs/architecture.md not readable";
  return readLayerMap(doc);
}

TEST(Layers, TheMapOfDocsArchitectureNamesEveryFolderOnceAndHasNoCycle) {
  const LayerMap map = documentedMap();
  ASSERT_GE(map.restsOn.size(), 10u) << "no table \"| folder | rests on | ...\" in docs/architecture.md";
  EXPECT_EQ(joined(mapProblems(map)), "");
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(kSourceDir / "src" / "polycrack")) {
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  }
  for (const std::string& f : folders) EXPECT_EQ(map.restsOn.count(f), 1u) << "src/polycrack/" << f << "/ is not on the map";
  for (const auto& [f, below] : map.restsOn) EXPECT_EQ(folders.count(f), 1u) << "the map's " << f << "/ is no folder";
}

TEST(Layers, EveryIncludeOfTheLibraryPointsDownTheMap) {
  const LayerMap map = documentedMap();
  ASSERT_GE(map.restsOn.size(), 10u);
  const fs::path root = kSourceDir / "src" / "polycrack";
  std::vector<std::string> problems;
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file() || (extension != ".hpp" && extension != ".cpp")) continue;
    const fs::path relative = fs::relative(entry.path(), root);
    if (relative.begin() == relative.end() || std::next(relative.begin()) == relative.end()) continue;  // no folder
    std::ifstream source(entry.path());
    const std::vector<std::string> p =
        includeProblems(map, relative.begin()->string(), "src/polycrack/" + relative.generic_string(), source);
    problems.insert(problems.end(), p.begin(), p.end());
    ++files;
  }
  EXPECT_GT(files, 100u);
  EXPECT_EQ(joined(problems), "");
}

// The program, the Python module and the benchmarks stand above the library: they read the step's
// workspace, never write it (no folder-private header of the library).
TEST(Layers, TheProgramModuleAndBenchmarksIncludeNoFolderPrivateHeader) {
  std::vector<std::string> problems;
  std::size_t files = 0;
  for (const char* top : {"apps", "python", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kSourceDir / top)) {
      const std::string extension = entry.path().extension().string();
      if (!entry.is_regular_file() || (extension != ".hpp" && extension != ".cpp")) continue;
      std::ifstream source(entry.path());
      std::string line;
      for (int number = 1; std::getline(source, line); ++number) {
        const std::optional<std::string> included = quotedInclude(line);
        if (included && kFolderPrivateHeaders.count(*included) > 0) {
          problems.push_back(fs::relative(entry.path(), kSourceDir).generic_string() + ":" + std::to_string(number) +
                             ": includes " + *included);
        }
      }
      ++files;
    }
  }
  EXPECT_GT(files, 10u);
  EXPECT_EQ(joined(problems), "");
}

// The checker itself: on a small map, an include down (directly and through a layer) passes, an
// include up or sideways and one outside "polycrack/<folder>/" are reported, and a cycle is found.
TEST(Layers, TheCheckReportsAnUpwardOrSidewaysIncludeAndACycle) {
  std::istringstream doc(
      "text\n"
      "| folder | rests on | holds |\n"
      "|---|---|---|\n"
      "| `core/` | | vectors |\n"
      "| `model/` | `core/` | data |\n"
      "| `force/` | `model/` | laws |\n"
      "| `contact/` | `model/` | detection |\n"
      "\n"
      "| folder | rests on | holds |\n");
  const LayerMap map = readLayerMap(doc);
  ASSERT_EQ(map.restsOn.size(), 4u);
  EXPECT_EQ(joined(mapProblems(map)), "");
  std::istringstream down("#include \"polycrack/model/system.hpp\"\n#include \"polycrack/core/vec2.hpp\"\n"
                          "#include <vector>\n#include \"polycrack/force/bond_forces.hpp\"\n");
  EXPECT_EQ(includeProblems(map, "force", "force/a.cpp", down).size(), 0u);
  std::istringstream up("// a comment\n#include \"polycrack/force/bonds.hpp\"\n  #  include \"polycrack/contact/x.hpp\"\n"
                        "#include \"polycrack/core/vec2.hpp\"\n#include \"bonds.hpp\"\n");
  const std::vector<std::string> problems = includeProblems(map, "model", "model/system.hpp", up);
  ASSERT_EQ(problems.size(), 3u) << joined(problems);
  EXPECT_EQ(problems[0], "model/system.hpp:2: model/ includes polycrack/force/bonds.hpp, but model/ rests on core "
                         "(docs/architecture.md)");
  EXPECT_NE(problems[1].find("model/system.hpp:3: model/ includes polycrack/contact/x.hpp"), std::string::npos);
  EXPECT_NE(problems[2].find("model/system.hpp:5: \"bonds.hpp\" is not of the form"), std::string::npos);
  std::istringstream sideways("#include \"polycrack/contact/x.hpp\"\n");
  EXPECT_EQ(includeProblems(map, "force", "force/a.cpp", sideways).size(), 1u);
  // a folder-private header: its own folder includes it, a folder above does not
  std::istringstream privateOwn("#include \"polycrack/sim/step_workspace.hpp\"\n");
  std::istringstream privateAbove("#include \"polycrack/sim/step_workspace.hpp\"\n");
  LayerMap withSim = map;
  withSim.restsOn["sim"] = {"force", "contact"};
  withSim.restsOn["experiments"] = {"sim"};
  EXPECT_EQ(includeProblems(withSim, "sim", "sim/step.cpp", privateOwn).size(), 0u);
  const std::vector<std::string> privateProblems =
      includeProblems(withSim, "experiments", "experiments/lab_test.cpp", privateAbove);
  ASSERT_EQ(privateProblems.size(), 1u);
  EXPECT_EQ(privateProblems[0], "experiments/lab_test.cpp:1: experiments/ includes polycrack/sim/step_workspace.hpp, "
                                "which only sim/ includes");

  std::istringstream cyclic("| folder | rests on | holds |\n|---|---|---|\n| `a/` | `b/` | |\n| `b/` | `c/` | |\n"
                            "| `c/` | `a/` | |\n| `d/` | `e/` | |\n");
  const std::vector<std::string> cycleProblems = mapProblems(readLayerMap(cyclic));
  EXPECT_EQ(cycleProblems.size(), 4u) << joined(cycleProblems);  // a, b, c in the cycle; d rests on no row
}

}  // namespace

// The Python module `polycrack` (docs/python.md): the library's run of a config into its run
// directory (run/run_request: what `polycrack run` does), and a laboratory test to step, watch
// and read from Python with numpy views of its state. Bad input raises polycrack.ConfigError (a
// ValueError) with the command line's one-line message; the GIL is released while the test
// steps, and Ctrl-C ends the step loop after the current output row with KeyboardInterrupt, the
// test still usable.
#include <dlfcn.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/io/config/config.hpp"
#include "polycrack/io/reports/plot_process.hpp"
#include "polycrack/io/reports/run_directory.hpp"
#include "polycrack/run/run_request.hpp"
#include "polycrack/specimen/generator.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace polycrack::python {
namespace {

// Bad input (config, specimen, run directory): polycrack.ConfigError, a ValueError.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The run's stop flag (RunControl::stop): raised when Python has a pending signal.
volatile std::sig_atomic_t gStop = 0;

py::object fromJson(const nlohmann::json& value) { return py::module_::import("json").attr("loads")(value.dump()); }

// polycrack.run: runConfig with Python's signals as the stop flag; the summary as a dict.
py::dict runConfigFile(const fs::path& config, const fs::path& out, const std::vector<std::string>& overrides,
                       int threads, bool plots, bool force) {
  gStop = 0;
  bool interrupted = false;
  RunHooks hooks;
  hooks.control.stop = &gStop;
  hooks.control.plots = plots;
  hooks.control.onRow = [&interrupted](const LabTest&) {
    py::gil_scoped_acquire gil;
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;  // the KeyboardInterrupt stays set until the run has written its checkpoint
      gStop = 1;
    }
  };
  RunReport report;
  {
    py::gil_scoped_release release;
    report = runConfig({config, out, overrides, threads, force}, hooks);
  }
  if (interrupted) throw py::error_already_set();
  if (report.status == kRunBadInput) throw InputError(report.error);
  if (report.status == kRunOutputError) throw std::runtime_error(report.error);
  py::object file = py::module_::import("builtins").attr("open")((out / "summary.json").string());
  py::dict summary = py::module_::import("json").attr("load")(file);
  file.attr("close")();
  return summary;
}

// A test of the rig with the parameters and the specimen it refers to.
class Test {
 public:
  Test(SimulationParameters parameters, int threads) : parameters_(std::move(parameters)) {
    threads_ = applyThreads(parameters_, threads);
    try {
      specimen_ = generateSpecimen(parameters_.specimen);
    } catch (const SpecimenError& e) {
      throw InputError(e.what());
    }
    test_ = std::make_unique<LabTest>(parameters_, specimen_);
  }

  static std::unique_ptr<Test> fromFile(const fs::path& file, const std::vector<std::string>& overrides, int threads) {
    try {
      return std::make_unique<Test>(loadConfig(file, overrides), threads);
    } catch (const ConfigError& e) {
      throw InputError(e.what());
    }
  }
  static std::unique_ptr<Test> fromToml(const std::string& text, const std::vector<std::string>& overrides,
                                        int threads) {
    try {
      return std::make_unique<Test>(parseConfig(text, "<toml>", overrides), threads);
    } catch (const ConfigError& e) {
      throw InputError(e.what());
    }
  }

  // Up to `rows` output rows (fewer when the run ends); calls onRow after each. Returns whether
  // the test is still running. A pending signal raises (KeyboardInterrupt) between rows.
  bool advance(int rows, const std::optional<py::function>& onRow) {
    bool running = test_->endReason() == EndReason::Running;
    for (int r = 0; r < rows && running; ++r) running = step(onRow);
    return running;
  }

  // Rows until the run ends, or until the simulated time reaches `time` [s], or until the load has
  // fallen below `fraction` of the peak after the peak.
  bool advanceTo(std::optional<double> time, std::optional<double> fraction, const std::optional<py::function>& onRow) {
    bool running = test_->endReason() == EndReason::Running;
    const auto reached = [&] {
      if (time && test_->system().time >= *time) return true;
      if (fraction && test_->hasPeak() && test_->series().rowCount() - 1 > test_->peakRow() &&
          test_->series().last(channel::kLoad) < *fraction * test_->atPeak(channel::kLoad)) {
        return true;
      }
      return false;
    };
    while (running && !reached()) running = step(onRow);
    return running;
  }

  const LabTest& lab() const { return *test_; }
  const Specimen& specimen() const { return specimen_; }
  const SimulationParameters& parameters() const { return parameters_; }

  py::dict series() const {
    const Series& s = test_->series();
    py::dict columns;
    for (std::size_t c = 0; c < s.channels().size(); ++c) {
      py::array_t<double> values(static_cast<py::ssize_t>(s.rowCount()));
      auto v = values.mutable_unchecked<1>();
      for (std::size_t r = 0; r < s.rowCount(); ++r) v(static_cast<py::ssize_t>(r)) = s.at(r, c);
      columns[py::str(s.channels()[c].name)] = values;
    }
    return columns;
  }

  py::object summary() const {
    RunFigures figures;
    figures.threads = threads_;
    figures.endReason = endReasonName(test_->endReason());
    return fromJson(makeSummary(*test_, figures, parametersToJson(parameters_), specimen_.subParticleCount));
  }

 private:
  bool step(const std::optional<py::function>& onRow) {
    bool running = false;
    {
      py::gil_scoped_release release;
      running = test_->advance();
    }
    if (onRow) (*onRow)();
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    return running;
  }

  SimulationParameters parameters_;
  Specimen specimen_;
  std::unique_ptr<LabTest> test_;
  int threads_ = 1;
};

// A read-only numpy view of `count` rows of `columns` doubles at `data`, alive as long as `owner`.
py::array view(const double* data, std::size_t count, std::size_t columns, py::handle owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count)}, strides{static_cast<py::ssize_t>(columns * sizeof(double))};
  if (columns > 1) {
    shape.push_back(static_cast<py::ssize_t>(columns));
    strides.push_back(sizeof(double));
  }
  py::array a(py::dtype::of<double>(), shape, strides, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// The folder of the plotting scripts from the place of this shared object (the build tree and an
// install have the same layout: LIB/python3/dist-packages/ -> share/polycrack/).
void findScripts() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&findScripts), &info) != 0 && info.dli_fname != nullptr) {
    setScriptsDirectory(fs::path(info.dli_fname).parent_path() / POLYCRACK_PYTHON_SCRIPTS_RELATIVE_DIR);
  }
}

}  // namespace
}  // namespace polycrack::python

PYBIND11_MODULE(polycrack, m) {
  using namespace polycrack;
  using namespace polycrack::python;
  m.doc() = "polycrack: DEM of concrete fracture (docs/python.md). Lengths in m, forces in N, stresses in Pa, time in s.";
  findScripts();
  py::register_exception<InputError>(m, "ConfigError", PyExc_ValueError);

  m.def("run", &runConfigFile, py::arg("config"), py::kw_only(), py::arg("out"),
        py::arg("set") = std::vector<std::string>{}, py::arg("threads") = 0, py::arg("plots") = true,
        py::arg("force") = false,
        "Runs the TOML config file to its end like `polycrack run CONFIG --out OUT --set ...`: the same outputs\n"
        "in OUT (summary.json, series.csv, breaks.csv, vtk/, pictures/) and the summary as a dict. `set` holds\n"
        "overrides as --set takes them ('section.key=value'); threads 0 = run.threads of the config. Bad input\n"
        "raises ConfigError with the program's message; Ctrl-C stops after the current row with a checkpoint\n"
        "(continue with `polycrack resume OUT`) and raises KeyboardInterrupt.");

  py::class_<Test>(m, "Test", "A laboratory test on the rig (docs/tests.md), stepped from Python.")
      .def_static("from_file", &Test::fromFile, py::arg("config"), py::arg("set") = std::vector<std::string>{},
                  py::arg("threads") = 0, "The test of a TOML config file, with --set overrides.")
      .def_static("from_toml", &Test::fromToml, py::arg("text"), py::arg("set") = std::vector<std::string>{},
                  py::arg("threads") = 0, "The test of a TOML text, with --set overrides.")
      .def("advance", &Test::advance, py::arg("rows") = 1, py::arg("on_row") = py::none(),
           "Runs `rows` output rows (output.every steps each; fewer at the end), calling on_row() after each. "
           "Returns whether the test still runs.")
      .def("advance_to", &Test::advanceTo, py::kw_only(), py::arg("time") = py::none(),
           py::arg("load_fraction") = py::none(), py::arg("on_row") = py::none(),
           "Runs rows until the end, or until the time [s] is reached, or until the load has fallen below "
           "load_fraction of the peak after the peak. Returns whether the test still runs.")
      .def("run_to_end", [](Test& t, const std::optional<py::function>& onRow) { return t.advanceTo({}, {}, onRow); },
           py::arg("on_row") = py::none(), "Runs to the end of the test (its end criteria).")
      .def_property_readonly("kind", [](const Test& t) { return std::string(t.lab().experiment().kind()); })
      .def_property_readonly("end_reason", [](const Test& t) { return std::string(endReasonName(t.lab().endReason())); })
      .def_property_readonly("step", [](const Test& t) { return t.lab().system().stepCount; })
      .def_property_readonly("time", [](const Test& t) { return t.lab().system().time; }, "simulated time [s]")
      .def_property_readonly("time_step", [](const Test& t) { return t.lab().system().timeStep; }, "dt [s]")
      .def_property_readonly("particle_count", [](const Test& t) { return t.lab().system().particleCount(); })
      .def_property_readonly("bond_count", [](const Test& t) { return t.lab().system().bonds.size(); })
      .def_property_readonly("series", &Test::series, "the series as {channel: numpy array}, one value per row (a copy)")
      .def_property_readonly("peak_row", [](const Test& t) -> py::object {
        return t.lab().hasPeak() ? py::cast(t.lab().peakRow()) : py::none();
      }, "the row of the largest load_N, None before the first row")
      .def("summary", &Test::summary, "summary.json's content for the current state, as a dict")
      .def_property_readonly("positions", [](py::object self) {
        const System& s = self.cast<const Test&>().lab().system();
        return view(&s.position[0].x, s.particleCount(), 2, self);
      }, "particle centroids (N, 2) [m]: a read-only view of the state")
      .def_property_readonly("velocities", [](py::object self) {
        const System& s = self.cast<const Test&>().lab().system();
        return view(&s.velocity[0].x, s.particleCount(), 2, self);
      }, "particle velocities (N, 2) [m/s]: a read-only view")
      .def_property_readonly("angles", [](py::object self) {
        const System& s = self.cast<const Test&>().lab().system();
        return view(s.angle.data(), s.particleCount(), 1, self);
      }, "particle rotations since the start (N,) [rad]: a read-only view")
      .def_property_readonly("forces", [](py::object self) {
        const System& s = self.cast<const Test&>().lab().system();
        return view(&s.force[0].x, s.particleCount(), 2, self);
      }, "forces on the particles of the last evaluation (N, 2) [N]: a read-only view")
      .def_property_readonly("broken", [](py::object self) {
        const System& s = self.cast<const Test&>().lab().system();
        py::array a(py::dtype::of<std::uint8_t>(), {static_cast<py::ssize_t>(s.bonds.size())}, {1}, s.bonds.broken.data(),
                    self);
        a.attr("setflags")(py::arg("write") = false);
        return a;
      }, "the bonds' broken flags (B,) uint8: a read-only view")
      .def_property_readonly("bonds", [](const Test& t) {
        const System& s = t.lab().system();
        py::array_t<std::uint32_t> pairs({static_cast<py::ssize_t>(s.bonds.size()), py::ssize_t{2}});
        auto p = pairs.mutable_unchecked<2>();
        for (std::size_t k = 0; k < s.bonds.size(); ++k) {
          p(static_cast<py::ssize_t>(k), 0) = s.bonds.first[k];
          p(static_cast<py::ssize_t>(k), 1) = s.bonds.second[k];
        }
        return pairs;
      }, "the bonded particle pairs (B, 2) (a copy)")
      .def_property_readonly("polygons", [](const Test& t) {
        const std::vector<ConvexPolygon>& particles = t.specimen().particles;
        std::size_t total = 0;
        for (const ConvexPolygon& p : particles) total += static_cast<std::size_t>(p.count);
        py::array_t<double> vertices({static_cast<py::ssize_t>(total), py::ssize_t{2}});
        py::array_t<std::int64_t> offsets(static_cast<py::ssize_t>(particles.size() + 1));
        auto v = vertices.mutable_unchecked<2>();
        auto o = offsets.mutable_unchecked<1>();
        py::ssize_t k = 0;
        o(0) = 0;
        for (std::size_t i = 0; i < particles.size(); ++i) {
          for (int j = 0; j < particles[i].count; ++j, ++k) {
            v(k, 0) = particles[i][j].x;
            v(k, 1) = particles[i][j].y;
          }
          o(static_cast<py::ssize_t>(i + 1)) = k;
        }
        return py::make_tuple(vertices, offsets);
      }, "the specimen's particles as generated: (vertices (V, 2) [m], offsets (N + 1,)); particle i is "
         "vertices[offsets[i]:offsets[i + 1]], counter-clockwise")
      .def_property_readonly("outline", [](const Test& t) {
        const std::vector<Vec2>& outline = t.specimen().outline;
        py::array_t<double> a({static_cast<py::ssize_t>(outline.size()), py::ssize_t{2}});
        auto v = a.mutable_unchecked<2>();
        for (std::size_t i = 0; i < outline.size(); ++i) {
          v(static_cast<py::ssize_t>(i), 0) = outline[i].x;
          v(static_cast<py::ssize_t>(i), 1) = outline[i].y;
        }
        return a;
      }, "the specimen's outline (M, 2) [m], counter-clockwise");
}

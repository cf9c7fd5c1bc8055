// The Python module `polycrack` (docs/python.md): the library's run of a config into its run
// directory (run/run_request: what `polycrack run` does), and a laboratory test of either
// dimension (the plane rig, the 3D compression) to step, watch and read from Python with numpy
// views of its state. Bad input raises polycrack.ConfigError (a
// ValueError) with the command line's one-line message; the GIL is released while the test
// steps, and Ctrl-C ends the step loop after the current output row with KeyboardInterrupt, the
// test still usable. A Test has one user at a time: a call from a second Python thread while
// another runs the test raises RuntimeError (TestUse).
#include <dlfcn.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/core/parallel.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/reports/plot_process.hpp"
#include "polycrack/reports/run_directory.hpp"
#include "polycrack/run/calibration_search_run.hpp"
#include "polycrack/run/run3d.hpp"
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

// --- a config as a Python dict -------------------------------------------------------------------
// The dict becomes TOML text that parseConfig reads with the same validation and messages as a
// file: {"specimen": {"width": 0.1}, "run": {"threads": 2}} -> "[specimen]\nwidth = 0.1\n...".
// Sections are dicts (nested dicts are sub-tables), values are bool, int, float (repr: the
// shortest text that reads back to the same double), str, or lists of these.

bool isBareKey(const std::string& key) {
  if (key.empty()) return false;
  for (const char c : key) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-')) return false;
  }
  return true;
}

// A TOML basic string: quotes, backslashes and control characters escaped; UTF-8 kept.
std::string tomlString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", u);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string tomlKey(const std::string& key) { return isBareKey(key) ? key : tomlString(key); }

std::string tomlValue(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return tomlString(value.cast<std::string>());
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    std::size_t i = 0;
    for (const py::handle item : value) out += (i++ > 0 ? ", " : "") + tomlValue(item, where);
    return out + "]";
  }
  // numpy scalars and other numbers: through float / int when they say they are numbers.
  if (py::hasattr(value, "__index__")) return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::hasattr(value, "__float__")) return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  throw InputError("<dict>: " + where + ": a " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                   " has no TOML form (use a bool, int, float, str or a list of them)");
}

void appendTable(const py::dict& table, const std::string& prefix, std::string* out) {
  for (const auto& [k, v] : table) {  // the plain values first, then the sub-tables
    const std::string key = py::str(k).cast<std::string>();
    if (!py::isinstance<py::dict>(v)) *out += tomlKey(key) + " = " + tomlValue(v, prefix + key) + "\n";
  }
  for (const auto& [k, v] : table) {
    const std::string key = py::str(k).cast<std::string>();
    if (py::isinstance<py::dict>(v)) {
      const std::string header = prefix.empty() ? tomlKey(key) : prefix + tomlKey(key);
      *out += "\n[" + header + "]\n";
      appendTable(v.cast<py::dict>(), header + ".", out);
    }
  }
}

std::string tomlFromDict(const py::dict& config) {
  std::string text;
  appendTable(config, "", &text);
  return text;
}

// A config given as a path (str or os.PathLike) or a dict.
struct ConfigSource {
  fs::path file;     // the file, or "<dict>"
  std::string text;  // the dict's TOML (empty for a file)
};

ConfigSource configSource(const py::object& config) {
  if (py::isinstance<py::dict>(config)) return {"<dict>", tomlFromDict(config.cast<py::dict>())};
  return {config.cast<fs::path>(), {}};
}

py::dict readSummary(const fs::path& dir) {
  py::object file = py::module_::import("builtins").attr("open")((dir / "summary.json").string());
  py::dict summary = py::module_::import("json").attr("load")(file);
  file.attr("close")();
  return summary;
}

// polycrack.run: runConfig with Python's signals as the stop flag; the summary as a dict.
py::dict runConfigFile(const py::object& config, const fs::path& out, const std::vector<std::string>& overrides,
                       int threads, bool plots, bool force) {
  const ConfigSource source = configSource(config);
  gStop = 0;
  bool interrupted = false;
  RunHooks hooks;
  hooks.control.stop = &gStop;
  hooks.control.plots = plots;
  hooks.control.onRow = [&interrupted](const TestRun&) {
    py::gil_scoped_acquire gil;
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;  // the KeyboardInterrupt stays set until the run has written its checkpoint
      gStop = 1;
    }
  };
  RunRequest request{source.file, out, overrides, threads, force, source.text};
  RunReport report;
  {
    py::gil_scoped_release release;
    report = runConfig(request, hooks);
  }
  if (interrupted) throw py::error_already_set();
  if (report.status == kRunBadInput) throw InputError(report.error);
  if (report.status == kRunOutputError) throw std::runtime_error(report.error);
  return readSummary(out);
}

// polycrack.calibrate: runCalibrationSearch; calibration.json as a dict. `targets` is
// {name: value} in SI units, given to the search as "name=value,..." (floats by repr, which reads
// back to the same double; a value that is no number is passed as its text and refused by name).
py::dict calibrateConfig(const py::object& config, const py::object& targets, const std::string& concreteClass,
                         const fs::path& out, const std::vector<std::string>& overrides, int threads, double tolerance,
                         int maxEvaluations, int seeds, int testSize, bool plots) {
  const ConfigSource source = configSource(config);
  CalibrationSearchRequest request;
  request.config = RunRequest{source.file, out, overrides, threads, false, source.text};
  if (!targets.is_none()) {
    for (const auto& [name, value] : targets.cast<py::dict>()) {
      std::string text;
      try {
        text = py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
      } catch (const py::error_already_set&) {
        text = py::str(value).cast<std::string>();
      }
      request.targets += (request.targets.empty() ? "" : ",") + py::str(name).cast<std::string>() + "=" + text;
    }
    if (request.targets.empty()) throw InputError("targets: an empty dict (give {name: value}, e.g. {\"f_c\": 38e6})");
  }
  request.concreteClass = concreteClass;
  request.options.tolerance = tolerance;
  request.options.maxEvaluations = maxEvaluations;
  request.options.seedCount = seeds;
  request.testSize = testSize;
  request.plots = plots;
  CalibrationSearchReport report;
  {
    py::gil_scoped_release release;
    report = runCalibrationSearch(request, {});
  }
  if (report.status == kRunBadInput) throw InputError(report.error);
  py::object file = py::module_::import("builtins").attr("open")((out / "calibration.json").string());
  py::dict record = py::module_::import("json").attr("load")(file);
  file.attr("close")();
  return record;
}

// The RVE fields as {name: numpy array (N,)}: stresses [Pa], strains [-], the set area [m^2], the status.
py::dict fieldsDict(const RveFields& f) {
  const auto column = [](const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  py::dict d;
  d["stress_xx_Pa"] = column(f.stressXx);
  d["stress_yy_Pa"] = column(f.stressYy);
  d["stress_xy_Pa"] = column(f.stressXy);
  d["strain_xx"] = column(f.strainXx);
  d["strain_yy"] = column(f.strainYy);
  d["strain_xy"] = column(f.strainXy);
  d["set_area_m2"] = column(f.setArea);
  py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(f.status.size()));
  std::copy(f.status.begin(), f.status.end(), status.mutable_data());
  d["status"] = status;
  return d;
}

// The thread that uses a Test now (none: std::thread::id{}). Every method that reads or changes
// the test's state holds a TestUse: the GIL is released while the test steps, so without it a
// second Python thread could read or step the test in the middle of a step. Nested uses by the
// same thread (an on_row callback that reads the test) are the same use.
class TestUse {
 public:
  explicit TestUse(std::atomic<std::thread::id>& owner) : owner_(owner) {
    const std::thread::id me = std::this_thread::get_id();
    std::thread::id none;
    if (owner_.compare_exchange_strong(none, me)) return;
    if (none == me) {
      nested_ = true;
      return;
    }
    throw std::runtime_error("polycrack.Test: another thread is running this test (a Test has one user at a time)");
  }
  ~TestUse() {
    if (!nested_) owner_.store(std::thread::id{});
  }
  TestUse(const TestUse&) = delete;
  TestUse& operator=(const TestUse&) = delete;

 private:
  std::atomic<std::thread::id>& owner_;
  bool nested_ = false;
};

// A call that the test's dimension does not have (a 3D test's RVE fields, polygons, phases; a
// plane test's orientations): NotImplementedError, naming the call and what to use instead.
struct NotInThisDimension : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The state a view of polycrack.Test shows, per particle and per bond, in the dimension's own
// arrays: `components` (2 or 3) doubles per position, velocity and force.
struct StateArrays {
  const double* position = nullptr;  // [m]
  const double* velocity = nullptr;  // [m/s]
  const double* force = nullptr;     // [N]
  const std::uint8_t* broken = nullptr;
  const std::uint32_t* bondFirst = nullptr;
  const std::uint32_t* bondSecond = nullptr;
  std::size_t particles = 0, bonds = 0;
  std::size_t components = 2;
};

// One dimension's test as polycrack.Test holds it: its parameters, its specimen and the TestRun
// that every shared call drives (rows, series, peak, summary, checkpoints: experiments/test_run.hpp),
// and the artifacts of its run directory for the run policy (run/run_session.hpp RunArtifacts).
// Built on the heap and never moved: the test refers to the specimen and the parameters.
class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  virtual ~Model() = default;

  virtual TestRun& run() = 0;
  virtual const TestRun& run() const = 0;
  virtual const SimulationParameters& parameters() const = 0;
  // The run policy over `dir`, which prepareRunDirectory made (fresh: the specimen's frame is
  // written) or which holds the run being resumed (`frames`: those of vtk/run.pvd at its checkpoint).
  virtual std::unique_ptr<RunSession> openSession(const fs::path& dir, const std::vector<PvdEntry>* frames,
                                                  const RunControl& control) = 0;
  // summary.json's content for the current state (reports/run_directory, reports/compression3d_report).
  virtual nlohmann::json summary(const RunFigures& figures) const = 0;
  virtual StateArrays arrays() const = 0;
  virtual int threadCount() const = 0;
};

// The plane test on the rig (experiments/lab_test).
class PlaneModel final : public Model {
 public:
  // Throws SpecimenError when the specimen cannot hold the test.
  PlaneModel(SimulationParameters parameters, Specimen specimen)
      : parameters_(std::move(parameters)), specimen_(std::move(specimen)), test_(parameters_, specimen_) {}

  TestRun& run() override { return test_; }
  const TestRun& run() const override { return test_; }
  const SimulationParameters& parameters() const override { return parameters_; }
  std::unique_ptr<RunSession> openSession(const fs::path& dir, const std::vector<PvdEntry>* frames,
                                          const RunControl& control) override {
    visuals_ = std::make_unique<RunVisuals>(dir, specimen_, parameters_);
    if (frames != nullptr) {
      visuals_->restoreFrames(*frames);
    } else {
      visuals_->writeSpecimen(test_.system());
    }
    return std::make_unique<RunSession>(dir, parameters_, specimen_, test_, *visuals_, control);
  }
  nlohmann::json summary(const RunFigures& figures) const override {
    return makeSummary(test_, figures, parametersToJson(parameters_), specimen_.subParticleCount);
  }
  StateArrays arrays() const override {
    const System& s = test_.system();
    return {&s.position[0].x, &s.velocity[0].x, &s.force[0].x, s.bonds.broken.data(), s.bonds.first.data(),
            s.bonds.second.data(), s.particleCount(), s.bonds.size(), 2};
  }
  int threadCount() const override { return test_.system().threadCount; }

  const LabTest& lab() const { return test_; }
  const Specimen& specimen() const { return specimen_; }

 private:
  SimulationParameters parameters_;
  Specimen specimen_;
  LabTest test_;
  std::unique_ptr<RunVisuals> visuals_;  // with a run directory
};

// The 3D compression (experiments3d/compression3d) and its artifacts (run/run3d).
class Model3D final : public Model {
 public:
  // `source` names the config in the message of a specimen that cannot be generated (InputError).
  Model3D(SimulationParameters parameters, const fs::path& source) : parameters_(std::move(parameters)) {
    RunRequest request;
    request.config = source;
    std::string error;
    if (!checkRunInput3D(request, parameters_, &specimen_, &test_, &error)) throw InputError(error);
  }

  TestRun& run() override { return *test_; }
  const TestRun& run() const override { return *test_; }
  const SimulationParameters& parameters() const override { return parameters_; }
  std::unique_ptr<RunSession> openSession(const fs::path& dir, const std::vector<PvdEntry>* frames,
                                          const RunControl& control) override {
    artifacts_ = std::make_unique<Compression3DArtifacts>(dir, parameters_, *test_);
    if (frames != nullptr) artifacts_->restoreFrames(*frames);
    return std::make_unique<RunSession>(dir, parameters_, *artifacts_, control);
  }
  nlohmann::json summary(const RunFigures& figures) const override {
    return makeSummary3D(*test_, figures, parametersToJson(parameters_));
  }
  StateArrays arrays() const override {
    const System3D& s = test_->system();
    return {&s.state.position[0].x, &s.state.velocity[0].x, &s.state.force[0].x, s.state.bondBroken.data(),
            s.constants.bondFirst.data(), s.constants.bondSecond.data(), s.particleCount(), s.state.bondBroken.size(), 3};
  }
  int threadCount() const override { return test_->system().threadCount; }

  const Compression3DTest& solid() const { return *test_; }

 private:
  SimulationParameters parameters_;
  Specimen3D specimen_;
  std::optional<Compression3DTest> test_;
  std::unique_ptr<Compression3DArtifacts> artifacts_;  // with a run directory
};

// The model of valid parameters of either dimension, with the run's thread count put into them
// (*team: the count it runs with). `source` names the config in the messages (InputError).
std::unique_ptr<Model> buildModel(const fs::path& source, SimulationParameters parameters, int threads, int* team) {
  *team = applyThreads(parameters, threads);
  if (parameters.specimen.dimensions == 3) return std::make_unique<Model3D>(std::move(parameters), source);
  try {
    Specimen specimen = generateSpecimen(parameters.specimen);
    return std::make_unique<PlaneModel>(std::move(parameters), std::move(specimen));
  } catch (const SpecimenError& e) {
    throw InputError(source.string() + ": " + e.what());  // the generator's refusal, or the specimen cannot hold the test
  }
}

// A test of either dimension (Model) with the parameters and the specimen it refers to; with a run
// directory, it steps under the run policy (run/run_session: VTK frames, series and checkpoints at
// their cadence) and writes the outputs of `polycrack run` there. Every call that means the same in
// both dimensions goes through the TestRun.
class Test {
 public:
  Test(std::unique_ptr<Model> model, int threads) : model_(std::move(model)), threads_(threads) {}

  static std::unique_ptr<Test> fromSource(const ConfigSource& source, const std::vector<std::string>& overrides,
                                          int threads, const std::optional<fs::path>& out, bool force, bool plots) {
    RunRequest request;
    request.config = source.file;
    request.configText = source.text;
    request.overrides = overrides;
    SimulationParameters parameters;
    std::string error;
    if (!loadRunParameters(request, &parameters, &error)) throw InputError(error);
    int team = 1;
    std::unique_ptr<Model> model = buildModel(source.file, std::move(parameters), threads, &team);
    auto test = std::make_unique<Test>(std::move(model), team);
    if (out) test->attach(*out, force, plots);
    return test;
  }
  static std::unique_ptr<Test> fromFile(const fs::path& file, const std::vector<std::string>& overrides, int threads,
                                        const std::optional<fs::path>& out, bool force, bool plots) {
    return fromSource({file, {}}, overrides, threads, out, force, plots);
  }
  static std::unique_ptr<Test> fromToml(const std::string& text, const std::vector<std::string>& overrides,
                                        int threads, const std::optional<fs::path>& out, bool force, bool plots) {
    if (text.empty()) throw InputError("<toml>: the config text is empty");
    return fromSource({"<toml>", text}, overrides, threads, out, force, plots);
  }
  static std::unique_ptr<Test> fromDict(const py::dict& config, const std::vector<std::string>& overrides,
                                        int threads, const std::optional<fs::path>& out, bool force, bool plots) {
    return fromSource({"<dict>", tomlFromDict(config)}, overrides, threads, out, force, plots);
  }

  // A test from a checkpoint of either dimension: `path` is a run directory (its checkpoint.bin;
  // the test goes on writing that directory's outputs, like `polycrack resume DIR`) or a
  // checkpoint file.
  static std::unique_ptr<Test> resume(const fs::path& path, int threads, bool plots) {
    std::error_code ec;
    const bool directory = fs::is_directory(path, ec);
    const fs::path file = directory ? path / kCheckpointFileName : path;
    Checkpoint checkpoint;
    SimulationParameters parameters;
    std::string error;
    if (!loadCheckpointInput(file, &checkpoint, &parameters, nullptr, &error)) throw InputError(error);
    int team = 1;
    std::unique_ptr<Model> model = buildModel(file, std::move(parameters), threads, &team);
    auto test = std::make_unique<Test>(std::move(model), team);
    CheckpointRunInfo info;
    try {
      info = restoreCheckpoint(checkpoint, test->model_->run());
    } catch (const CheckpointError& e) {
      throw InputError(e.what());
    }
    if (directory) {
      for (const fs::path& d : {path / "vtk", path / "pictures"}) fs::create_directories(d);
      test->startSession(path, info.wallSeconds, plots, &info.frames);
    }
    return test;
  }

  // Up to `rows` output rows (fewer when the run ends); calls onRow after each. Returns whether
  // the test is still running. A pending signal raises (KeyboardInterrupt) between rows.
  // With `steps`: the rows that cover that many time steps (a row is output.every steps).
  bool advance(int rows, std::optional<std::int64_t> steps, const std::optional<py::function>& onRow) {
    TestUse use(owner_);
    if (steps) return advanceTo(run().counts().steps + *steps, {}, {}, onRow);
    bool running = run().endReason() == EndReason::Running;
    for (int r = 0; r < rows && running; ++r) running = step(onRow);
    return running;
  }

  // Rows until the run ends, or until the step count reaches `stepCount`, or the simulated time
  // reaches `time` [s], or the load has fallen below `fraction` of the peak after the peak.
  bool advanceTo(std::optional<std::int64_t> stepCount, std::optional<double> time, std::optional<double> fraction,
                 const std::optional<py::function>& onRow) {
    TestUse use(owner_);
    const TestRun& test = run();
    bool running = test.endReason() == EndReason::Running;
    const auto reached = [&] {
      const TestCounts counts = test.counts();
      if (stepCount && counts.steps >= *stepCount) return true;
      if (time && counts.time >= *time) return true;
      if (fraction && test.hasPeak() && test.series().rowCount() - 1 > test.peakRow() &&
          test.series().last(channel::kLoad) < *fraction * test.atPeak(channel::kLoad)) {
        return true;
      }
      return false;
    };
    while (running && !reached()) running = step(onRow);
    return running;
  }

  // To the end; with a run directory, then every output is written there. Returns the summary.
  py::object runToEnd(const std::optional<py::function>& onRow) {
    TestUse use(owner_);
    advanceTo({}, {}, {}, onRow);
    return session_ ? writeOutputs() : summary();
  }

  // Every output of `polycrack run` for the state as it stands, into the run directory.
  py::object writeOutputs() {
    TestUse use(owner_);
    if (!session_) throw std::runtime_error("this test has no run directory: make it with out=DIR to write outputs");
    RunOutcome outcome;
    {
      py::gil_scoped_release release;
      outcome = session_->finish();
    }
    return readSummary(session_->directory());
  }

  void saveCheckpoint(const fs::path& file) const {
    TestUse use(owner_);
    std::string payload;
    if (session_) {
      payload = session_->checkpointPayload();
    } else {
      encodeCheckpointPayload(model_->run(), model_->parameters(), {}, &payload);
    }
    writeCheckpointFile(file, sealCheckpoint(payload));
  }

  py::dict rveFields(std::optional<double> radius) {
    TestUse use(owner_);
    const PlaneModel& plane = this->plane("rve_fields", "the RVE fields are of the plane model (docs/model.md section 7)");
    if (!radius) return fieldsDict(plane.lab().fields());
    if (!(*radius > 0.0)) throw InputError("rve_fields: radius = " + std::to_string(*radius) + " m: must be > 0");
    RveFields fields;
    {
      py::gil_scoped_release release;
      RveAnalysis analysis(plane.lab().system(), plane.specimen().outline, *radius);
      analysis.evaluate(plane.lab().system(), &fields);
    }
    return fieldsDict(fields);
  }

  // The test's state for a reader that holds a TestUse (use()).
  const TestRun& run() const { return model_->run(); }
  const Model& model() const { return *model_; }
  // The plane test for a call that only it has, else NotImplementedError naming `call` with `why`.
  const PlaneModel& plane(const char* call, const char* why) const {
    if (const auto* p = dynamic_cast<const PlaneModel*>(model_.get())) return *p;
    throw NotInThisDimension(std::string("polycrack.Test.") + call + ": not for a 3D test (specimen.dimensions = 3): " +
                             why + "; docs/python.md lists what a 3D test has");
  }
  // The 3D test for a call that only it has.
  const Model3D& solid(const char* call, const char* why) const {
    if (const auto* s = dynamic_cast<const Model3D*>(model_.get())) return *s;
    throw NotInThisDimension(std::string("polycrack.Test.") + call +
                             ": not for a plane test (specimen.dimensions = 2): " + why);
  }
  TestUse use() const { return TestUse(owner_); }
  int threads() const { return threads_; }
  std::optional<fs::path> directory() const {
    return session_ ? std::optional<fs::path>(session_->directory()) : std::nullopt;
  }

  py::dict series() const {
    TestUse use(owner_);
    const Series& s = run().series();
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
    TestUse use(owner_);
    RunFigures figures;
    figures.threads = threads_;
    figures.endReason = endReasonName(run().endReason());
    return fromJson(model_->summary(figures));
  }

 private:
  TestRun& run() { return model_->run(); }

  void attach(const fs::path& dir, bool force, bool plots) {
    std::string error;
    if (!prepareRunDirectory(dir, force, model_->parameters(), &error)) throw InputError(error);
    startSession(dir, 0.0, plots, nullptr);
  }

  void startSession(const fs::path& dir, double wallSecondsBefore, bool plots, const std::vector<PvdEntry>* frames) {
    RunControl control;
    control.plots = plots;
    control.threads = threads_;
    control.wallSecondsBefore = wallSecondsBefore;
    session_ = model_->openSession(dir, frames, control);
  }

  bool step(const std::optional<py::function>& onRow) {
    bool running = false;
    {
      py::gil_scoped_release release;
      running = session_ ? session_->advanceRow() : run().advance();
    }
    if (onRow) (*onRow)();
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    return running;
  }

  std::unique_ptr<Model> model_;
  std::unique_ptr<RunSession> session_;  // with a run directory (destroyed before the model it drives)
  int threads_ = 1;
  mutable std::atomic<std::thread::id> owner_{};  // TestUse
};

// f(test) as the test's reader (TestUse): a property of the Test.
template <class F>
auto reading(F f) {
  return [f](const Test& t) {
    const auto use = t.use();
    return f(t);
  };
}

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

// A read-only numpy view of `count` bytes (flags, phases) at `data`, alive as long as `owner`.
py::array byteView(const std::uint8_t* data, std::size_t count, py::handle owner) {
  py::array a(py::dtype::of<std::uint8_t>(), {static_cast<py::ssize_t>(count)}, {1}, data, owner);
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
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const NotInThisDimension& e) {
      PyErr_SetString(PyExc_NotImplementedError, e.what());
    }
  });
  m.attr("openmp") = parallelThreadsAvailable();

  m.def("run", &runConfigFile, py::arg("config"), py::kw_only(), py::arg("out"),
        py::arg("set") = std::vector<std::string>{}, py::arg("threads") = 0, py::arg("plots") = true,
        py::arg("force") = false,
        "Runs a config (a TOML file's path, or a dict of sections) to its end like `polycrack run CONFIG --out OUT\n"
        "--set ...`: the same outputs in OUT (summary.json, series.csv, breaks.csv, vtk/, pictures/) and the summary\n"
        "as a dict. `set` holds overrides as --set takes them ('section.key=value'); threads 0 = run.threads of the\n"
        "config. Bad input raises ConfigError with the program's message; Ctrl-C stops after the current row with\n"
        "a checkpoint (continue with `polycrack resume OUT` or Test.resume(OUT)) and raises KeyboardInterrupt.");

  m.def("calibrate", &calibrateConfig, py::arg("config"), py::kw_only(), py::arg("targets") = py::none(),
        py::arg("concrete_class") = "", py::arg("out"), py::arg("set") = std::vector<std::string>{}, py::arg("threads") = 0,
        py::arg("tolerance") = 0.05, py::arg("max_evaluations") = 40, py::arg("seeds") = 3, py::arg("test_size") = 0,
        py::arg("plots") = true,
        "Searches the bond law's parameters of a config (a TOML file's path, or a dict of sections) that meet\n"
        "`targets` ({name: value}, SI units: f_c, f_t, f_ct_sp, E, ratio, eps_c1) or the mean values of\n"
        "`concrete_class` (fib Model Code 2010, 'C12/15' .. 'C90/105'), like `polycrack calibrate CONFIG --target ...\n"
        "--out OUT`: the same outputs in OUT (calibration.json, calibrated.toml, pictures/), a rerun into OUT\n"
        "continues; returns calibration.json as a dict. Bad input raises ConfigError with the program's message.");

  const auto none = py::none();
  py::class_<Test>(m, "Test", "A laboratory test of a config (docs/tests.md), plane or 3D (specimen.dimensions), "
                             "stepped from Python.")
      .def_static("from_file", &Test::fromFile, py::arg("config"), py::arg("set") = std::vector<std::string>{},
                  py::arg("threads") = 0, py::kw_only(), py::arg("out") = none, py::arg("force") = false, py::arg("plots") = true,
                  "The test of a TOML config file, with --set overrides. With out=DIR it steps under the run "
                  "policy of `polycrack run` (VTK frames, series and checkpoints at their cadence in DIR) and "
                  "write_outputs() / run_to_end() write the program's outputs there (the matplotlib plots with plots).")
      .def_static("from_toml", &Test::fromToml, py::arg("text"), py::arg("set") = std::vector<std::string>{},
                  py::arg("threads") = 0, py::kw_only(), py::arg("out") = none, py::arg("force") = false, py::arg("plots") = true,
                  "The test of a TOML text, with --set overrides (out= as from_file).")
      .def_static("from_dict", &Test::fromDict, py::arg("config"), py::arg("set") = std::vector<std::string>{},
                  py::arg("threads") = 0, py::kw_only(), py::arg("out") = none, py::arg("force") = false, py::arg("plots") = true,
                  "The test of a config given as {section: {key: value}} (the keys of docs/config.md), with --set "
                  "overrides (out= as from_file).")
      .def_static("resume", &Test::resume, py::arg("path"), py::arg("threads") = 0, py::kw_only(),
                  py::arg("plots") = true,
                  "The test of a checkpoint, bit for bit: `path` is a run directory (its checkpoint.bin; the test "
                  "goes on writing that directory like `polycrack resume DIR`) or a checkpoint file.")
      .def("advance", &Test::advance, py::arg("rows") = 1, py::kw_only(), py::arg("steps") = py::none(),
           py::arg("on_row") = py::none(),
           "Runs `rows` output rows (output.every steps each; fewer at the end), or with steps= the rows that "
           "cover that many time steps, calling on_row() after each row. Returns whether the test still runs.")
      .def("advance_to", &Test::advanceTo, py::kw_only(), py::arg("step") = py::none(), py::arg("time") = py::none(),
           py::arg("load_fraction") = py::none(), py::arg("on_row") = py::none(),
           "Runs rows until the end, or until the step count reaches `step`, or the time [s] is reached, or the "
           "load has fallen below load_fraction of the peak after the peak. Returns whether the test still runs.")
      .def("run_to_end", &Test::runToEnd, py::arg("on_row") = py::none(),
           "Runs to the end of the test (its end criteria); with a run directory, writes every output there. "
           "Returns the summary as a dict.")
      .def("write_outputs", &Test::writeOutputs,
           "Writes every output of `polycrack run` for the state as it stands into the run directory (a test "
           "that still runs reads as interrupted, with its checkpoint); returns the summary as a dict.")
      .def("save_checkpoint", &Test::saveCheckpoint, py::arg("file"),
           "Writes the test's state to a checkpoint file (the format of checkpoint.bin); Test.resume(file) "
           "continues from it bit for bit.")
      .def("rve_fields", &Test::rveFields, py::kw_only(), py::arg("radius") = py::none(),
           "The RVE (Hill-averaged) stress [Pa] and strain [-] per particle as {name: numpy array (N,)}, NaN "
           "where a particle has no value (status != 0). Without radius: the fields of the last series row "
           "(analysis.rve_radius); with radius [m]: evaluated now for that radius.")
      .def_property_readonly("directory", &Test::directory, "the run directory, or None")
      .def_property_readonly("dimensions", reading([](const Test& t) { return t.run().dimensions(); }),
                             "specimen.dimensions of the test: 2 (the plane model) or 3 (polyhedra)")
      .def_property_readonly("rve_radius", reading([](const Test& t) {
        return t.plane("rve_radius", "the RVE fields are of the plane model").lab().rveAnalysis().radius();
      }), "the RVE radius of the run's fields (analysis.rve_radius) [m]; a plane test's")
      .def_property_readonly("kind", reading([](const Test& t) { return std::string(t.run().kind()); }))
      .def_property_readonly("end_reason", reading([](const Test& t) {
        return std::string(endReasonName(t.run().endReason()));
      }))
      .def_property_readonly("step", reading([](const Test& t) { return t.run().counts().steps; }))
      .def_property_readonly("time", reading([](const Test& t) { return t.run().counts().time; }), "simulated time [s]")
      .def_property_readonly("time_step", reading([](const Test& t) { return t.run().counts().timeStep; }), "dt [s]")
      .def_property_readonly("particle_count", reading([](const Test& t) { return t.run().counts().particles; }))
      .def_property_readonly("bond_count", reading([](const Test& t) { return t.run().counts().bonds; }))
      .def_property_readonly("threads", reading([](const Test& t) { return t.model().threadCount(); }),
                             "the threads of this test's parallel loops: threads=, else run.threads, else OpenMP's "
                             "default (1 in a build without OpenMP)")
      .def_property_readonly("sweep_threads", reading([](const Test& t) {
        return t.plane("sweep_threads", "the 3D step keeps no record of its team").lab().system().workspace().sweepRanges.team;
      }), "the threads that ran the particle sweep of the last step, as OpenMP formed its team (1 when the sweep ran "
          "serially: below the parallel threshold, core/parallel.hpp); a plane test's")
      .def_property_readonly("series", &Test::series, "the series as {channel: numpy array}, one value per row (a copy)")
      .def_property_readonly("peak_row", [](const Test& t) -> py::object {
        const auto use = t.use();
        return t.run().hasPeak() ? py::cast(t.run().peakRow()) : py::none();
      }, "the row of the largest load_N, None before the first row")
      .def("summary", &Test::summary, "summary.json's content for the current state, as a dict")
      .def_property_readonly("positions", [](py::object self) {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const StateArrays a = t.model().arrays();
        return view(a.position, a.particles, a.components, self);
      }, "particle centroids (N, 2) in a plane test, (N, 3) in a 3D one [m]: a read-only view of the state")
      .def_property_readonly("velocities", [](py::object self) {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const StateArrays a = t.model().arrays();
        return view(a.velocity, a.particles, a.components, self);
      }, "particle velocities (N, 2) or (N, 3) [m/s]: a read-only view")
      .def_property_readonly("angles", [](py::object self) {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const System& s = t.plane("angles", "a polyhedron turns about three axes: read orientations (N, 4)").lab().system();
        return view(s.angle.data(), s.particleCount(), 1, self);
      }, "particle rotations since the start (N,) [rad]: a read-only view; a plane test's")
      .def_property_readonly("orientations", [](py::object self) {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const System3D& s =
            t.solid("orientations", "a polygon turns about one axis: read angles (N,) [rad]").solid().system();
        return view(&s.state.orientation[0].w, s.particleCount(), 4, self);
      }, "each polyhedron's orientation (N, 4), the unit quaternion (w, x, y, z) from its principal frame to the "
         "world: a read-only view; a 3D test's")
      .def_property_readonly("forces", [](py::object self) {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const StateArrays a = t.model().arrays();
        return view(a.force, a.particles, a.components, self);
      }, "forces on the particles of the last evaluation (N, 2) or (N, 3) [N]: a read-only view")
      .def_property_readonly("broken", [](py::object self) {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const StateArrays a = t.model().arrays();
        return byteView(a.broken, a.bonds, self);
      }, "the bonds' broken flags (B,) uint8: a read-only view")
      .def_property_readonly("phases", [](py::object self) -> py::object {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const System& s = t.plane("phases", "a 3D specimen has no mesostructure yet").lab().system();
        if (s.phase.empty()) return py::none();
        return byteView(s.phase.data(), s.phase.size(), self);
      }, "each particle's phase (N,) uint8, 0 mortar, 1 aggregate ([mesostructure], docs/model.md section 10): a "
         "read-only view; None for a homogeneous lattice; a plane test's")
      .def_property_readonly("bond_phase_pairs", [](py::object self) -> py::object {
        const Test& t = self.cast<const Test&>();
        const auto use = t.use();
        const System& s = t.plane("bond_phase_pairs", "a 3D specimen has no mesostructure yet").lab().system();
        if (s.bonds.phasePair.empty()) return py::none();
        return byteView(s.bonds.phasePair.data(), s.bonds.phasePair.size(), self);
      }, "each bond's phase pair (B,) uint8, 0 mortar-mortar, 1 interface, 2 aggregate-aggregate (breaks.csv's "
         "phase_pair): a read-only view; None for a homogeneous lattice; a plane test's")
      .def_property_readonly("bonds", [](const Test& t) {
        const auto use = t.use();
        const StateArrays a = t.model().arrays();
        py::array_t<std::uint32_t> pairs({static_cast<py::ssize_t>(a.bonds), py::ssize_t{2}});
        auto p = pairs.mutable_unchecked<2>();
        for (std::size_t k = 0; k < a.bonds; ++k) {
          p(static_cast<py::ssize_t>(k), 0) = a.bondFirst[k];
          p(static_cast<py::ssize_t>(k), 1) = a.bondSecond[k];
        }
        return pairs;
      }, "the bonded particle pairs (B, 2) (a copy)")
      .def_property_readonly("polygons", [](const Test& t) {
        const auto use = t.use();
        const std::vector<ConvexPolygon>& particles =
            t.plane("polygons", "its particles are polyhedra (`polycrack generate` writes them, specimen.vtu)").specimen().particles;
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
         "vertices[offsets[i]:offsets[i + 1]], counter-clockwise; a plane test's")
      .def_property_readonly("outline", [](const Test& t) {
        const auto use = t.use();
        const std::vector<Vec2>& outline =
            t.plane("outline", "its outline is a box or a cylinder of specimen.*").specimen().outline;
        py::array_t<double> a({static_cast<py::ssize_t>(outline.size()), py::ssize_t{2}});
        auto v = a.mutable_unchecked<2>();
        for (std::size_t i = 0; i < outline.size(); ++i) {
          v(static_cast<py::ssize_t>(i), 0) = outline[i].x;
          v(static_cast<py::ssize_t>(i), 1) = outline[i].y;
        }
        return a;
      }, "the specimen's outline (M, 2) [m], counter-clockwise; a plane test's");
}

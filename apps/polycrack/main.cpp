// polycrack: the command line. Thin on purpose: parse, validate, hand over to the library.
//   polycrack run CONFIG.toml [--out DIR] [--set section.key=value]... [--threads N] [--quiet] [--force] [--no-plots]
//   polycrack generate CONFIG.toml [--out DIR] [--set ...]
//   polycrack check CONFIG.toml [--set ...]
//   polycrack resume DIR [--threads N] [--quiet] [--no-plots]
//   polycrack calibrate CONFIG.toml [--out DIR] [--set ...] [--threads N] [--quiet]
//                       [--target f_c=38e6,... | --class C30/37] [--tolerance T] [--max-evaluations N] [--seeds N] [--test-size N]
//   [mpirun -n P] polycrack ensemble CONFIG.toml --seeds A-B [--sweep section.key=v1,v2,...] --out DIR [...]
// Exit status: 0 done, 1 an output could not be written, 2 bad input (config, command line,
// checkpoint), 3 unstable simulation, 130 interrupted (docs/reliability.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "ensemble.hpp"
#include "polycrack/config/nearest_name.hpp"

int main(int argc, char** argv) {
  using namespace polycrack::app;
  CLI::App app{"polycrack: 2D DEM of concrete fracture (polygon particles, a breakable lattice of bars or beams)", "polycrack"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "polycrack 0.1.0");

  RunOptions run;
  CLI::App* runCommand = app.add_subcommand("run", "run the laboratory test of CONFIG.toml (test.kind) to its end");
  runCommand->add_option("config", run.config, "TOML config (docs/config.md)")->required();
  runCommand->add_option("--out", run.out, "output directory (default: out/<config name>)");
  runCommand->add_option("--set", run.overrides, "override a key: section.key=value (repeatable)");
  runCommand->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  runCommand->add_flag("--quiet", run.quiet, "no progress output");
  runCommand->add_flag("--force", run.force, "overwrite an output directory of another run");
  runCommand->add_flag("--no-plots", run.noPlots, "skip the matplotlib plots (draw them later with /usr/bin/python3 plot_run.py DIR, from scripts/ or an install's share/polycrack/)");

  RunOptions generate;
  CLI::App* generateCommand = app.add_subcommand("generate", "generate the specimen: picture, VTK and counts");
  generateCommand->add_option("config", generate.config, "TOML config")->required();
  generateCommand->add_option("--out", generate.out, "output directory (default: out/<config name>)");
  generateCommand->add_option("--set", generate.overrides, "override a key: section.key=value (repeatable)");
  generateCommand->add_flag("--force", generate.force, "overwrite an existing output directory");

  RunOptions check;
  CLI::App* checkCommand = app.add_subcommand("check", "validate CONFIG.toml and print every resolved parameter");
  checkCommand->add_option("config", check.config, "TOML config")->required();
  checkCommand->add_option("--set", check.overrides, "override a key: section.key=value (repeatable)");

  RunOptions resume;
  CLI::App* resumeCommand =
      app.add_subcommand("resume", "continue the run in DIR from DIR/checkpoint.bin (same outputs, bit for bit)");
  resumeCommand->add_option("dir", resume.out, "run directory of `polycrack run` holding checkpoint.bin")->required();
  resumeCommand->add_option("--threads", resume.threads, "OpenMP threads (default: as the run)")->check(CLI::Range(1, 1024));
  resumeCommand->add_flag("--quiet", resume.quiet, "no progress output");
  resumeCommand->add_flag("--no-plots", resume.noPlots, "skip the matplotlib plots");

  RunOptions calibrate;
  CLI::App* calibrateCommand = app.add_subcommand(
      "calibrate", "virtual lab tests of CONFIG's material: E, nu, f_c, f_t (docs/calibration.md)");
  calibrateCommand->add_option("config", calibrate.config, "TOML config: its material, bonds and particle size")->required();
  calibrateCommand->add_option("--out", calibrate.out, "output directory (default: out/<config name>-calibration)");
  calibrateCommand->add_option("--set", calibrate.overrides, "override a key: section.key=value (repeatable)");
  calibrateCommand->add_option("--threads", calibrate.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  calibrateCommand->add_flag("--quiet", calibrate.quiet, "no progress output and no table");
  calibrateCommand->add_flag("--no-plots", calibrate.noPlots,
                              "search: skip the pictures (draw them later with /usr/bin/python3 plot_calibration.py DIR)");
  CalibrationTargetOptions calibrationTarget;
  calibrateCommand->add_option("--target", calibrationTarget.targets,
                               "search the bond law for targets name=value,... (SI units; f_c, f_t, f_ct_sp, E, ratio, eps_c1)");
  calibrateCommand->add_option("--class", calibrationTarget.concreteClass,
                               "search for the mean values of a fib Model Code 2010 class, C12/15 .. C90/105");
  calibrateCommand->add_option("--tolerance", calibrationTarget.tolerance, "relative miss allowed on every target (default 0.05)")
      ->check(CLI::Range(1e-4, 0.5));
  calibrateCommand->add_option("--max-evaluations", calibrationTarget.maxEvaluations, "most evaluations of the search (default 40)")
      ->check(CLI::Range(1, 10000));
  calibrateCommand->add_option("--seeds", calibrationTarget.seeds, "lattices per evaluation (default 3)")->check(CLI::Range(3, 100));
  calibrateCommand->add_option("--test-size", calibrationTarget.testSize,
                               "the compression square's (3D: cube's) side in particle sizes, the disc (cylinder) 1.5 "
                               "times it, the G_F beam's depth half of it (default 20; 3D 8; at least 8, 3D 6)")
      ->check(CLI::Range(1, 100));

  EnsembleOptions ensemble;
  CLI::App* ensembleCommand = addEnsembleCommand(app, ensemble);

  // A first word that is no subcommand (CLI11 would only say that one is required).
  if (argc > 1 && argv[1][0] != '-') {
    const std::string_view word = argv[1];
    const std::string_view subcommands[] = {"run", "generate", "check", "resume", "calibrate", "ensemble"};
    if (std::find(std::begin(subcommands), std::end(subcommands), word) == std::end(subcommands)) {
      const std::string_view nearest = polycrack::nearestName(word.substr(0, 100), subcommands);
      std::fprintf(stderr, "polycrack: unknown subcommand '%.100s'%s%s%s (the subcommands are run, generate, check, resume, calibrate, "
                   "ensemble; "
                   "see polycrack --help)\n",
                   argv[1], nearest.empty() ? "" : " (did you mean '", std::string(nearest).c_str(),
                   nearest.empty() ? "" : "'?)");
      return kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "polycrack: %s (see polycrack --help)\n", e.what());
    return kExitBadInput;
  }
  try {
    if (runCommand->parsed()) return runLabTest(run);
    if (generateCommand->parsed()) return generateSpecimenFiles(generate);
    if (checkCommand->parsed()) return checkConfig(check);
    if (resumeCommand->parsed()) return resumeLabTest(resume);
    if (calibrateCommand->parsed()) return calibrateMaterial(calibrate, calibrationTarget);
    if (ensembleCommand->parsed()) return runEnsemble(ensemble);
  } catch (const std::exception& e) {
    // Input errors are handled in the commands; what reaches here is an output that could not be
    // written (disk full, permissions) or memory exhaustion.
    std::fprintf(stderr, "polycrack: error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitBadInput;
}

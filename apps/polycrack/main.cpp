// polycrack: the command line. Thin on purpose: parse, validate, hand over to the library.
//   polycrack run CONFIG.toml [--out DIR] [--set section.key=value]... [--threads N] [--quiet] [--force]
//   polycrack generate CONFIG.toml [--out DIR] [--set ...]
//   polycrack check CONFIG.toml [--set ...]
// Exit status: 0 done, 2 bad input, 3 unstable simulation, 130 interrupted.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace polycrack::app;
  CLI::App app{"polycrack: 2D DEM of concrete fracture (polygon particles, breakable bar lattice)", "polycrack"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "polycrack 0.1.0");

  RunOptions run;
  CLI::App* runCommand = app.add_subcommand("run", "run the compression test of CONFIG.toml to collapse");
  runCommand->add_option("config", run.config, "TOML config (docs/config.md)")->required();
  runCommand->add_option("--out", run.out, "output directory (default: out/<config name>)");
  runCommand->add_option("--set", run.overrides, "override a key: section.key=value (repeatable)");
  runCommand->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  runCommand->add_flag("--quiet", run.quiet, "no progress output");
  runCommand->add_flag("--force", run.force, "overwrite an output directory of another run");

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
  if (runCommand->parsed()) return runCompressionTest(run);
  if (generateCommand->parsed()) return generateSpecimenFiles(generate);
  if (checkCommand->parsed()) return checkConfig(check);
  return kExitBadInput;
}

// knotspan: time-optimal B-spline trajectories for robot arms, checked by physics.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "planner/io/atomic_file.hpp"
#include "planner/io/interrupt_cleanup.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/version.hpp"

int main(int argc, char** argv) {
  using namespace knotspan::cli;
  // SIGINT/SIGTERM remove this run's temporaries and leave the output folder as it was.
  knotspan::install_interrupt_cleanup();
  CLI::App app{
      "knotspan: time-optimal, collision-free B-spline trajectories for robot arms, checked in MuJoCo"};
  app.set_version_flag("--version", std::string("knotspan ") + knotspan::version());
  app.require_subcommand(1);
  int exit_code = kOk;
  add_info_command(app, exit_code);
  add_formats_command(app, exit_code);
  add_plan_commands(app, exit_code);
  add_sim_commands(app, exit_code);
  add_bench_command(app, exit_code);
  add_export_command(app, exit_code);
  // CLI11 would only say "a subcommand is required"; name the word it did not know.
  auto known = [&](const char* name) {
    for (const CLI::App* sub : app.get_subcommands({}))
      if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::fprintf(stderr, "knotspan: error: unknown subcommand '%s' (see --help)\n",
                 knotspan::one_line(argv[1]).c_str());
    return kBadInput;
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
    std::fprintf(stderr, "knotspan: error: %s (see --help)\n", knotspan::one_line(e.what()).c_str());
    return kBadInput;
  } catch (const knotspan::InputError& e) {
    std::fprintf(stderr, "knotspan: error: %s\n", e.what());
    return kBadInput;
  } catch (const knotspan::OutputError& e) {
    std::fprintf(stderr, "knotspan: error: %s%s\n", e.what(),
                 e.folder_unchanged() ? " (the output folder keeps what it held before this run)" : "");
    return kOutputFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "knotspan: internal error: %s\n", knotspan::one_line(e.what()).c_str());
    return kInternalError;
  }
  return exit_code;
}

// mrmp: multi-robot motion planning and multi-agent pathfinding on roadmaps.

#include <cstdio>
#include <exception>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "mrmp/error.hpp"

int main(int argc, char** argv) {
  using namespace mrmp::cli;
  CLI::App app{"mrmp: multi-robot motion planning and multi-agent pathfinding on roadmaps"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrmp 0.1.0");
  std::vector<Command> commands = {
      addRoadmapCommand(app),  addGenerateCommand(app),   addSolveCommand(app),
      addValidateCommand(app), addExperimentCommand(app), addMergeCommand(app),
      addReportCommand(app),   addRenderCommand(app),     addRecommendCommand(app),
      addTopologyCommand(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {
    // "--jobs: must be at least 1 (got 0)": the rule is in the message already.
    std::cerr << "mrmp: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const CLI::ParseError& e) {
    std::cerr << "mrmp: error: " << e.what() << " (see --help)\n";
    return kExitBadInput;
  }
  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const mrmp::InputError& e) {
    std::cerr << "mrmp: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "mrmp: error: out of memory\n";
    return kExitNotOk;
  } catch (const std::exception& e) {
    std::cerr << "mrmp: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitBadInput;
}

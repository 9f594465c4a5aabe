#pragma once
// The CLI's subcommands. Each add*Command registers its options on `app` and returns the
// command: the subcommand it created and what runs it once the command line is parsed.

#include <cstdint>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "mrmp/path.hpp"

namespace mrmp {
struct Problem;
}  // namespace mrmp

namespace mrmp {
struct Advice;
struct AdviceModel;
enum class Preference : std::uint8_t;
}  // namespace mrmp

namespace mrmp::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int {
  kExitOk = 0,        ///< success (solved, valid...)
  kExitNotOk = 1,     ///< ran fine but the answer is negative (not solved, invalid plan...)
  kExitBadInput = 2,  ///< bad input: the message names it
};

/// A registered subcommand.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command addRoadmapCommand(CLI::App& app);
Command addGenerateCommand(CLI::App& app);
Command addSolveCommand(CLI::App& app);
Command addValidateCommand(CLI::App& app);
Command addExperimentCommand(CLI::App& app);
Command addMergeCommand(CLI::App& app);
Command addReportCommand(CLI::App& app);
Command addTopologyCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addRecommendCommand(CLI::App& app);

/// The solver advice (analysis/advice.hpp) for a built `problem`: the learned `model` when not
/// null, else the flowchart with `prefer` (cli/cmd_recommend.cpp; used by `solve --solver auto`).
Advice adviseProblem(const Problem& problem, Preference prefer, const AdviceModel* model);

/// Writes the HTML animation of `solution` on `problem` to `html_file` (cli/cmd_render.cpp;
/// used by `solve --render`). Throws InputError when it cannot be written.
void writePlanAnimation(const Problem& problem, const Solution& solution,
                        const std::string& html_file);

}  // namespace mrmp::cli

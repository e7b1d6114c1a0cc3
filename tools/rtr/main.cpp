// rtr: the command-line front end. Each subcommand lives in its own cmd_*.cpp.
#include "cmd_bench.h"
#include "cmd_diff.h"
#include "cmd_play.h"
#include "cmd_render.h"
#include "cmd_view.h"
#include "common.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <new>

int main(int argc, char** argv) {
  using namespace rtr::cli;
  CLI::App app{"rtr: the real-time rendering pipeline on Vulkan (lavapipe) with a CPU reference"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rtr 0.1.0");

  RenderArgs render;
  CLI::App* renderCmd = addRenderCommand(app, render);
  BenchArgs bench;
  CLI::App* benchCmd = addBenchCommand(app, bench);
  DiffArgs diff;
  CLI::App* diffCmd = addDiffCommand(app, diff);
  PlayArgs play;
  CLI::App* playCmd = addPlayCommand(app, play);
  ViewArgs view;
  CLI::App* viewCmd = addViewCommand(app, view);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line naming the problem, as every other bad input.
    std::fprintf(stderr, "rtr: %s (see rtr --help)\n", e.what());
    return kExitBadInput;
  }
  const char* name = renderCmd->parsed()  ? "render"
                     : benchCmd->parsed() ? "bench"
                     : diffCmd->parsed()  ? "diff"
                     : playCmd->parsed()  ? "play"
                                          : "view";
  // Host memory can run out anywhere (a CPU reference frame, an image copy, a decoder): the commands
  // that know what was asked catch it where they can; this is the last line, still one line and exit 1.
  try {
    if (renderCmd->parsed()) return runRender(render);
    if (benchCmd->parsed()) return runBench(bench);
    if (diffCmd->parsed()) return runDiff(diff);
    if (playCmd->parsed()) return runPlay(play);
    if (viewCmd->parsed()) return runView(view);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "rtr %s: out of host memory (std::bad_alloc)\n", name);
    return kExitFailure;
  }
  return kExitBadInput;
}

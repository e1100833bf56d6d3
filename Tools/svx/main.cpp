// svx: split-voxel volumes from the command line.
#include "Commands.h"
#include "MpiSession.h"
#include "VolumeFiles.h"

#include "svx/InputFile.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  const svxtool::MpiSession mpi(&argc, &argv);
  CLI::App app("svx: split-voxel volumes (Agus et al. 2010) from the command line.\n"
               "Run 'svx COMMAND --help' for the options of each command.",
    "svx");
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print the help of every command");
  app.set_version_flag("--version", "svx " SVX_VERSION);
  svxtool::addConvertCommand(app);
  svxtool::addMergeCommand(app);
  svxtool::addInfoCommand(app);
  svxtool::addResampleCommand(app);
  svxtool::addRenderCommand(app);
  svxtool::addStatuesCommand(app);
  svxtool::addCompareCommand(app);
  svxtool::addGenerateCommand(app);
  svxtool::addDemoCommand(app);
  svxtool::captureVtkMessages();
  // A file-size limit (ulimit -f) would kill the process mid-write; ignored, the write fails
  // with EFBIG instead, which the store reports as a full disk and rolls back.
  std::signal(SIGXFSZ, SIG_IGN);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::CallForAllHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::CallForVersion& e)
  {
    return app.exit(e);
  }
  catch (const CLI::ParseError& e)
  {
    app.exit(e);
    return 2;
  }
  catch (const svxtool::CommandError& e)
  {
    std::cerr << "svx: " << svx::printable(e.message) << "\n";
    return svxtool::MpiSession::failed(1);
  }
  catch (const std::exception& e)
  {
    std::cerr << "svx: " << svx::printable(e.what()) << "\n";
    return svxtool::MpiSession::failed(1);
  }
  return 0;
}

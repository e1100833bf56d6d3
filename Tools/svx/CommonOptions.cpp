// The options several subcommands share.
#include "Commands.h"

#include <CLI/CLI.hpp>

namespace svxtool
{

void addThreadsOption(CLI::App& command, int& threads)
{
  command.add_option("--threads", threads, "Worker threads (0: every core)")
    ->capture_default_str()
    ->check(CLI::Range(0, 4096));
}

} // namespace svxtool

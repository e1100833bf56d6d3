/**
 * @file Commands.h
 * @brief The subcommands of svx; each adds itself to the application.
 */
#pragma once

#include <string>

namespace CLI
{
class App;
}

namespace svxtool
{

void addConvertCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addResampleCommand(CLI::App& app);
void addGenerateCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addStatuesCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);

/// --threads T (0, the default, every core; at most 4096), shared by the commands that work in
/// parallel.
void addThreadsOption(CLI::App& command, int& threads);

/// Failure of a command that is the user's input (bad file, bad option value): exit code 1
/// with the message, never a crash.
struct CommandError
{
  std::string message;
};

} // namespace svxtool

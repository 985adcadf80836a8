// The aolab subcommands. Each returns the process exit code.
#pragma once

#include <span>
#include <string>

namespace aolab {

int run_command(std::span<const std::string> args);
int view_command(std::span<const std::string> args);
int plugins_command(std::span<const std::string> args);
int scenes_command(std::span<const std::string> args);
int compare_command(std::span<const std::string> args);
int reference_command(std::span<const std::string> args);
int bench_command(std::span<const std::string> args);  // also `bench merge`
int report_command(std::span<const std::string> args);
int tune_command(std::span<const std::string> args);
int recommend_command(std::span<const std::string> args);
int new_plugin_command(std::span<const std::string> args);
int check_command(std::span<const std::string> args);
int stability_command(std::span<const std::string> args);
int cache_command(std::span<const std::string> args);

}  // namespace aolab

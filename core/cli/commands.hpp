// The aolab subcommands, each declared on aolab's command line with what it does once parsed.
#pragma once

#include "cli/command_line.hpp"

#include <vector>

namespace aolab {

Command declare_run(CLI::App& aolab);
Command declare_view(CLI::App& aolab);
Command declare_reference(CLI::App& aolab);
Command declare_compare(CLI::App& aolab);
std::vector<Command> declare_bench(CLI::App& aolab);  // bench and bench merge
Command declare_report(CLI::App& aolab);
Command declare_stability(CLI::App& aolab);
Command declare_tune(CLI::App& aolab);
Command declare_recommend(CLI::App& aolab);
Command declare_cache(CLI::App& aolab);
Command declare_plugins(CLI::App& aolab);
Command declare_scenes(CLI::App& aolab);
Command declare_new_plugin(CLI::App& aolab);
Command declare_check(CLI::App& aolab);

}  // namespace aolab

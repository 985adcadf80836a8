// The Python scripts of scripts/, run on a results folder: report.py (the charts under
// DIR/charts/ and DIR/report.html of a bench) and tune_chart.py (DIR/search.png of a tune).
#pragma once

#include <filesystem>
#include <string>

namespace aolab {

// Runs the script with AOLAB_PYTHON, else Debian's /usr/bin/python3 (where python3-matplotlib
// installs), else the first python3 on PATH, with the declared metrics as JSON in AOLAB_METRICS
// (metric_declarations_json), so the scripts spell no metric's direction or meaning themselves. Returns the script's exit code; throws
// std::runtime_error when the script cannot be found or started.
int run_report_script(const std::filesystem::path& folder);
int run_tune_chart_script(const std::filesystem::path& folder);

// What a script's run tells the user: "wrote WRITTEN" on exit code 0 (returns 0), else one line
// naming what failed, where its numbers still are and, where there is one, the command that draws
// it again (returns 1).
struct ScriptOutputs {
  std::string what;                  // "the report"
  std::string written;               // "DIR/report.html"
  std::string kind;                  // of the numbers: "rows"
  std::filesystem::path numbers;     // DIR/results.csv
  std::string again;                 // "aolab report DIR"; empty: none
};
int announce_script_outcome(int status, const ScriptOutputs& outputs);

}  // namespace aolab

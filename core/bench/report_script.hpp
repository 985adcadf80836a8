// The Python scripts of scripts/, run on a results folder: report.py (the charts under
// DIR/charts/ and DIR/report.html of a bench) and tune_chart.py (DIR/search.png of a tune).
#pragma once

#include <filesystem>

namespace aolab {

// Runs the script with AOLAB_PYTHON, else Debian's /usr/bin/python3 (where python3-matplotlib
// installs), else the first python3 on PATH. Returns the script's exit code; throws
// std::runtime_error when the script cannot be found or started.
int run_report_script(const std::filesystem::path& folder);
int run_tune_chart_script(const std::filesystem::path& folder);

}  // namespace aolab

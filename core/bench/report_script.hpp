// scripts/report.py, run on a results folder: the charts under DIR/charts/ and DIR/report.html.
#pragma once

#include <filesystem>

namespace aolab {

// Runs the script with AOLAB_PYTHON, else Debian's /usr/bin/python3 (where python3-matplotlib
// installs), else the first python3 on PATH. Returns the script's exit code; throws
// std::runtime_error when the script cannot be found or started.
int run_report_script(const std::filesystem::path& folder);

}  // namespace aolab

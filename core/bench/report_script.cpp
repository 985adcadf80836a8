#include "bench/report_script.hpp"

#include "io/install_layout.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

namespace aolab {
namespace {

std::filesystem::path script_file(const std::string& name) {
  const std::filesystem::path script = install_layout().data_folder / "scripts" / name;
  if (!std::filesystem::is_regular_file(script)) throw std::runtime_error(script.string() + " not found");
  return script;
}

std::string python() {
  if (const char* chosen = std::getenv("AOLAB_PYTHON"); chosen && *chosen) return chosen;
  return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

int run_script(const std::string& name, const std::filesystem::path& folder) {
  const std::string interpreter = python();
  const std::string script = script_file(name).string();
  const std::string target = folder.string();
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("cannot start the report script: ") + std::strerror(errno));
  if (child == 0) {
    execlp(interpreter.c_str(), interpreter.c_str(), script.c_str(), target.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waiting for the report script: ") + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw std::runtime_error("cannot run " + interpreter + " for " + script + " (set AOLAB_PYTHON)");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int run_report_script(const std::filesystem::path& folder) { return run_script("report.py", folder); }
int run_tune_chart_script(const std::filesystem::path& folder) { return run_script("tune_chart.py", folder); }

int announce_script_outcome(int status, const ScriptOutputs& outputs) {
  if (status == 0) {
    std::cout << "wrote " << outputs.written << "\n";
    return 0;
  }
  std::cerr << "aolab: " << outputs.what << " failed (exit code " << status << "); the " << outputs.kind << " are in "
            << outputs.numbers.string();
  if (!outputs.again.empty()) std::cerr << ": run '" << outputs.again << "' again";
  std::cerr << "\n";
  return 1;
}

}  // namespace aolab

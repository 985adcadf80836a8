#include "bench/report_script.hpp"

#include "io/install_layout.hpp"
#include "metrics/metrics_json.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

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

// This process's environment and AOLAB_METRICS, the declared metrics as JSON: the scripts take the
// metrics' ids, meanings and which way each is better from there.
std::vector<std::string> script_environment() {
  std::vector<std::string> variables;
  for (char** variable = environ; *variable; ++variable)
    if (!std::string_view(*variable).starts_with("AOLAB_METRICS=")) variables.emplace_back(*variable);
  variables.push_back("AOLAB_METRICS=" + metric_declarations_json().dump());
  return variables;
}

// The null-terminated array of C strings exec takes; `texts` must outlive it.
std::vector<char*> exec_array(std::vector<std::string>& texts) {
  std::vector<char*> pointers;
  for (std::string& text : texts) pointers.push_back(text.data());
  pointers.push_back(nullptr);
  return pointers;
}

int run_script(const std::string& name, const std::filesystem::path& folder) {
  const std::string interpreter = python();
  const std::string script = script_file(name).string();
  std::vector<std::string> arguments{interpreter, script, folder.string()};
  std::vector<std::string> environment = script_environment();
  const std::vector<char*> argv = exec_array(arguments), envp = exec_array(environment);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("cannot start the report script: ") + std::strerror(errno));
  if (child == 0) {
    execvpe(interpreter.c_str(), argv.data(), envp.data());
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

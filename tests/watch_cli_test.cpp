// `aolab run --watch` as a user drives it: launched in the background, its files edited, stopped
// with Ctrl-C.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr milliseconds kPatience{20000};  // waited in full only when the command fails to answer

// The CLI running in the background, its stdout and stderr read through one pipe.
class BackgroundCli {
 public:
  explicit BackgroundCli(std::vector<std::string> arguments) {
    int ends[2];
    if (pipe(ends) != 0) throw std::runtime_error("pipe failed");
    arguments.insert(arguments.begin(), AOLAB_CLI);
    std::vector<char*> argv;  // made before fork: the child of a threaded process must not allocate
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(ends[1], STDOUT_FILENO);
      dup2(ends[1], STDERR_FILENO);
      close(ends[0]);
      close(ends[1]);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(ends[1]);
    output_fd_ = ends[0];
  }
  ~BackgroundCli() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(output_fd_);
  }
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;

  // Reads the output until `done` holds for it, the command closes it, or `timeout` passes.
  bool wait_for(const std::function<bool(const std::string&)>& done, milliseconds timeout = kPatience) {
    const Clock::time_point deadline = Clock::now() + timeout;
    while (!done(output_)) {
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
      pollfd readable{output_fd_, POLLIN, 0};
      if (left <= milliseconds::zero() || poll(&readable, 1, static_cast<int>(left.count())) <= 0) return false;
      std::array<char, 4096> buffer;
      const ssize_t length = read(output_fd_, buffer.data(), buffer.size());
      if (length <= 0) {
        closed_ = true;
        return done(output_);
      }
      output_.append(buffer.data(), static_cast<std::size_t>(length));
    }
    return true;
  }
  bool wait_for_text(const std::string& text) {
    return wait_for([&](const std::string& output) { return output.find(text) != std::string::npos; });
  }

  // Sends SIGINT and waits for the exit: its code, or -1 for a signal or no exit in time.
  int interrupt() {
    kill(pid_, SIGINT);
    wait_for([](const std::string&) { return false; });  // until it closes its output
    if (!closed_) return -1;
    int status = 0;
    const pid_t exited = waitpid(pid_, &status, 0);
    pid_ = -1;
    return exited > 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  const std::string& output() const { return output_; }

 private:
  pid_t pid_ = -1;
  int output_fd_ = -1;
  bool closed_ = false;
  std::string output_;
};

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

std::string depth_only_shader(const std::string& divisor) {
  return "#version 450 core\nuniform sampler2D u_depth;\nlayout(location = 0) out float o_ao;\n"
         "void main() { o_ao = exp(-texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r / " + divisor + "); }\n";
}

std::string pipeline(const std::string& ao_plugin) {
  return "output: {width: 32, height: 32}\n"
         "camera: {eye: [0, 2, 4], target: [0, 0, 0], fov_y_deg: 60}\n"
         "passes:\n  - {name: gbuffer, plugin: gbuffer}\n"
         "  - {name: ao, plugin: " + ao_plugin + ", inputs: {depth: gbuffer.depth}}\n";
}

void save_by_rename(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".saving";
  std::ofstream(temporary) << text;
  fs::rename(temporary, file);
}

// The CLI reads its shaders and plugins through the environment it inherits: both are put back.
class WatchCli : public testing::Test {
 protected:
  void SetUp() override {
    plugins();  // sets the test process's AOLAB_SHADER_PATH
    saved_shader_path_ = std::getenv("AOLAB_SHADER_PATH");
    setenv("AOLAB_SHADER_PATH", (shaders_.string() + ":" + saved_shader_path_).c_str(), 1);
    fs::create_directories(plugin_folder_);
    fs::copy_file(fs::path(AOLAB_TEST_PLUGIN_DIR) / "aolab_depth_only.so", plugin_folder_ / "aolab_depth_only.so");
    setenv("AOLAB_PLUGIN_PATH", plugin_folder_.c_str(), 1);
  }
  void TearDown() override {
    setenv("AOLAB_SHADER_PATH", saved_shader_path_.c_str(), 1);
    unsetenv("AOLAB_PLUGIN_PATH");
  }

  double ao_mean() const { return channel_stats(read_pfm(out_ / "ao.ao.pfm")).mean; }

  const fs::path folder_ = temp_dir();
  const fs::path shaders_ = folder_ / "shaders";
  const fs::path plugin_folder_ = folder_ / "plugins";
  const fs::path out_ = folder_ / "out";
  std::string saved_shader_path_;
};

TEST_F(WatchCli, RerendersOnEditsKeepsTheLastGoodOnErrorsAndStopsOnInterrupt) {
  const fs::path shader = write_file(shaders_ / "depth_only/depth_only.frag", depth_only_shader("10.0"));
  const fs::path config = write_file(folder_ / "pipeline.yaml", pipeline("depth_only"));
  const fs::path final_png = out_ / "final.png";
  BackgroundCli cli({"run", config.string(), "--watch", "--out", out_.string(), "--frames", "1", "--warmup", "0",
                     "--dump"});
  const auto renders = [](int count) {
    return [count](const std::string& output) { return count_of(output, "wrote ") == static_cast<std::size_t>(count); };
  };
  ASSERT_TRUE(cli.wait_for(renders(1)) && cli.wait_for_text("Ctrl-C stops")) << cli.output();
  const double over_ten = ao_mean();
  const fs::file_time_type first_write = fs::last_write_time(final_png);

  save_by_rename(shader, depth_only_shader("2.0"));
  ASSERT_TRUE(cli.wait_for([&](const std::string& output) {
    return renders(2)(output) && fs::last_write_time(final_png) != first_write;
  })) << cli.output();
  EXPECT_NE(cli.output().find("changed: " + shader.string() + "\n"), std::string::npos) << cli.output();
  EXPECT_NE(cli.output().find("wall ms"), cli.output().rfind("wall ms")) << "a timing table per render";
  const double over_two = ao_mean();
  EXPECT_LT(over_two, over_ten - 0.1);

  save_by_rename(shader, depth_only_shader("undefined_name"));
  ASSERT_TRUE(cli.wait_for_text(shader.string() + ":4: ")) << cli.output();
  ASSERT_TRUE(cli.wait_for_text("\n    void main() { o_ao = exp(-texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r / "
                                "undefined_name); }\n"))
      << cli.output();

  save_by_rename(config, pipeline("depth_onyl"));
  ASSERT_TRUE(cli.wait_for_text("unknown plugin 'depth_onyl'")) << cli.output();
  EXPECT_EQ(count_of(cli.output(), "wrote "), 2u) << "an error renders nothing";
  EXPECT_DOUBLE_EQ(ao_mean(), over_two);

  EXPECT_EQ(cli.interrupt(), 0) << cli.output();
}

TEST(WatchCliUsage, ReferenceIsRefusedWithWatch) {
  const CommandResult result = run_cli("run configs/alchemy.yaml --watch --reference");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("aolab: --reference cannot be combined with --watch"), std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace aolab::test

// `aolab CMD --help` is generated from the command's declaration: it names exactly the command's own
// options, and no other command's usage (issue 24: stability's help ended with bench's lines).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

namespace aolab::test {
namespace {

struct HelpCase {
  std::string command;
  std::set<std::string> options;  // positionals by their placeholder
};

void PrintTo(const HelpCase& help_case, std::ostream* out) { *out << help_case.command; }

const std::set<std::string> kPipeline = {"--size", "--set", "--scene", "--view", "--backend", "--device"};
const std::set<std::string> kReference = {"--rays", "--falloff", "--radius", "--no-cache", "--thickness",
                                          "--march-step", "--layers"};

std::set<std::string> joined(std::initializer_list<std::set<std::string>> sets) {
  std::set<std::string> all;
  for (const std::set<std::string>& set : sets) all.insert(set.begin(), set.end());
  return all;
}

const std::vector<HelpCase> kCommands = {
    {"run", joined({{"CONFIG", "--out", "--frames", "--warmup", "--dump", "--watch", "--strict", "--reference", "--limit"},
                    kPipeline, kReference})},
    {"view", joined({{"CONFIG", "--compare", "--compare-view", "--no-share", "--out", "--show", "--frames", "--screenshot"}, kPipeline})},
    {"reference", joined({{"CONFIG", "--out", "--screen-space"}, kPipeline, kReference})},
    {"compare", {"A.pfm", "B.pfm", "--mask", "--depth", "--json"}},
    {"bench", {"SWEEP.yaml", "--out", "--shard", "--quick", "--no-report", "--backend", "--device"}},
    {"bench merge", {"DIR...", "--out", "--no-report"}},
    {"report", {"DIR"}},
    {"stability", joined({{"CONFIG...", "--out", "--frames", "--rays", "--radii", "--no-report"}, kPipeline})},
    {"tune", {"CONFIG", "--reference-radius", "--scene", "--view", "--size", "--set", "--budget-ms", "--metric", "--params",
              "--evaluations", "--seed", "--validate", "--objective", "--prior", "--starts", "--rays", "--falloff", "--out", "--no-chart", "--all-techniques"}},
    {"recommend", {"--budget-ms", "--radius", "--metric", "DIR..."}},
    {"cache", {"--verify", "--prune", "--clear", "--max-size", "--older-than"}},
    {"plugins", {"--json", "--markdown", "--paths"}},
    {"scenes", {"--json", "--export", "--generate"}},
    {"new-plugin", {"NAME", "--dir", "--kind"}},
    {"check", {"PLUGIN..."}},
};

// The options the help lists: the first word of each line of its "options:" sections, up to the
// help of the command's own subcommands.
std::set<std::string> listed_options(const std::string& help) {
  std::set<std::string> options;
  std::istringstream lines(help);
  int usages = 0;
  bool in_options = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("usage: ") && ++usages > 1) break;
    if (line.ends_with("options:")) in_options = true;
    else if (line.empty()) in_options = false;
    else if (in_options && line.starts_with("  ") && line[2] != ' ')
      options.insert(line.substr(2, line.find(' ', 2) - 2));
  }
  return options;
}

// The help with every run of spaces and line breaks as one space: the words, however wrapped.
std::string flattened(const std::string& text) {
  std::istringstream words(text);
  std::string flat, word;
  while (words >> word) flat += (flat.empty() ? "" : " ") + word;
  return flat;
}

class CommandHelp : public testing::TestWithParam<HelpCase> {};

TEST_P(CommandHelp, ListsExactlyTheCommandsOwnOptions) {
  const HelpCase& expected = GetParam();
  const CommandResult help = run_cli(expected.command + " --help");
  ASSERT_EQ(help.exit_code, 0) << help.output;
  EXPECT_TRUE(help.output.starts_with("usage: aolab " + expected.command + " ")) << help.output;
  EXPECT_EQ(listed_options(help.output), expected.options) << help.output;
  for (const HelpCase& other : kCommands) {
    if (expected.command.starts_with(other.command) || other.command.starts_with(expected.command)) continue;
    EXPECT_EQ(help.output.find("usage: aolab " + other.command + " "), std::string::npos) << help.output;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryCommand, CommandHelp, testing::ValuesIn(kCommands),
                         [](const testing::TestParamInfo<HelpCase>& info) {
                           std::string name = info.param.command;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(AolabHelp, ListsEveryCommandWithItsSummary) {
  const CommandResult help = run_cli("--help");
  ASSERT_EQ(help.exit_code, 0) << help.output;
  for (const HelpCase& command : kCommands) {
    if (command.command.find(' ') != std::string::npos) continue;  // bench merge: in bench's help
    EXPECT_NE(help.output.find("\n  " + command.command + " "), std::string::npos) << command.command;
  }
  EXPECT_NE(help.output.find("  tune        Searches the AO pass's parameters for the lowest error"), std::string::npos)
      << help.output;
  const CommandResult bare = run_cli("");
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_EQ(bare.output, help.output);
}

TEST(AolabHelp, DeclaredDefaultsAndRangesAreShown) {
  const std::string stability = flattened(run_cli("stability --help").output);
  for (const char* declared :
       {"--size WxH the image size, as output.width and output.height (default 320x180)",
        "a scene file (default forge)", "replace both defaults) (default front)",
        "--radii R,R,... the radius case's radii in metres, at forge/front (default 0.1,0.3,1,3,10,30,100)",
        "--rays N reference rays per pixel, from 1 to 1048576 (default 256)", "from 2 to 1000 (default 16)"})
    EXPECT_NE(stability.find(declared), std::string::npos) << declared << "\n" << stability;
  const std::string run = flattened(run_cli("run --help").output);
  EXPECT_NE(run.find("--frames N measured frames after the warm-up; the outputs are the last one's, from 1 to 100000 "
                     "(default 10)"),
            std::string::npos)
      << run;
}

TEST(AolabHelp, AnUnknownCommandNamesTheCommands) {
  const CommandResult result = run_cli("rnu configs/alchemy.yaml");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, "aolab: unknown command 'rnu' (commands: run, view, reference, compare, bench, report, "
                           "stability, tune, recommend, cache, plugins, scenes, new-plugin, check, help)\n");
}

}  // namespace
}  // namespace aolab::test

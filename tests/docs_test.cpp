// The parts of README.md and docs/ made from declarations (the plugins' parameter tables, the
// commands' options) are generated; this keeps them so.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

// Every generated block of every page: the aolab arguments that print it, and what the page holds.
std::multimap<std::string, std::pair<fs::path, std::string>> generated_blocks() {
  const std::regex block(R"(<!-- aolab ([-\w ]+) -->\n([\s\S]*?)<!-- end -->)");
  std::vector<fs::path> pages{AOLAB_SOURCE_DIR "/README.md"};
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(AOLAB_SOURCE_DIR "/docs"))
    if (entry.path().extension() == ".md") pages.push_back(entry.path());
  std::multimap<std::string, std::pair<fs::path, std::string>> blocks;
  for (const fs::path& page : pages) {
    std::ifstream in(page);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    for (std::sregex_iterator match(text.begin(), text.end(), block), end; match != end; ++match)
      blocks.insert({(*match)[1].str(), {page, (*match)[2].str()}});
  }
  return blocks;
}

TEST(Docs, GeneratedPartsMatchTheDeclarations) {
  int parameter_tables = 0;
  for (const auto& [arguments, block] : generated_blocks()) {
    const CommandResult generated = run_cli(arguments);
    ASSERT_EQ(generated.exit_code, 0) << generated.output;
    EXPECT_EQ(block.second, generated.output)
        << block.first << " is stale for `aolab " << arguments << "`: run scripts/update-docs.py";
    parameter_tables += arguments.starts_with("plugins --markdown ");
  }
  EXPECT_GE(parameter_tables, 4);
}

TEST(Docs, TheReadmeListsTheCommandsAndDocsCommandsTheirOptions) {
  const auto blocks = generated_blocks();
  const auto summary = blocks.find("--help-summary-markdown");
  ASSERT_NE(summary, blocks.end());
  EXPECT_EQ(summary->second.first, fs::path(AOLAB_SOURCE_DIR "/README.md"));
  EXPECT_NE(summary->second.second.find("| `aolab tune` | Searches the AO pass's parameters"), std::string::npos);
  const auto options = blocks.find("--help-markdown");
  ASSERT_NE(options, blocks.end());
  EXPECT_EQ(options->second.first, fs::path(AOLAB_SOURCE_DIR "/docs/commands.md"));
  EXPECT_NE(options->second.second.find("| `--reference-radius R` | the radius in metres of the ray-traced AO to fit |"),
            std::string::npos)
      << options->second.second;
}

}  // namespace
}  // namespace aolab::test

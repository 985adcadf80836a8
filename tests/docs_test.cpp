// The parameter tables in docs/ are generated from the plugins' declarations; this keeps them so.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

TEST(Docs, ParameterTablesMatchThePluginDeclarations) {
  const std::regex block(R"(<!-- aolab plugins --markdown (\w+) -->\n([\s\S]*?)<!-- end -->)");
  int tables = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(AOLAB_SOURCE_DIR "/docs")) {
    if (entry.path().extension() != ".md") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    for (std::sregex_iterator match(text.begin(), text.end(), block), end; match != end; ++match) {
      const CommandResult generated = run_cli("plugins --markdown " + (*match)[1].str());
      ASSERT_EQ(generated.exit_code, 0) << generated.output;
      EXPECT_EQ((*match)[2].str(), generated.output)
          << entry.path() << " is stale for plugin " << (*match)[1] << ": run scripts/update-docs.py";
      ++tables;
    }
  }
  EXPECT_GE(tables, 4);
}

}  // namespace
}  // namespace aolab::test

#include "shader/source_excerpt.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aolab::test {
namespace {

TEST(SourceExcerpt, EachPlaceIsFollowedByItsLineOnceAfterItsLastMessage) {
  const std::string file = write_file(temp_dir() / "ao.frag", "#version 450 core\n  float x = y;\nvoid main() {}\n").string();
  const std::string message = file + ":2: error: `y' undeclared\n" + file + ":2: error: candidates are:\n" +
                              file + ":3: warning: empty\nno place here\n" + file + ":9: error: past the end";
  EXPECT_EQ(with_source_lines(message), file + ":2: error: `y' undeclared\n" + file + ":2: error: candidates are:\n" +
                                            "      float x = y;\n" + file + ":3: warning: empty\n" +
                                            "    void main() {}\nno place here\n" + file + ":9: error: past the end");
}

TEST(SourceExcerpt, AConfigLocationWithAColumnGetsItsLine) {
  const std::string file = write_file(temp_dir() / "pipeline.yaml", "output: {width: 0}\n").string();
  EXPECT_EQ(with_source_lines(file + ":1:17: error: output.width = 0 is out of range"),
            file + ":1:17: error: output.width = 0 is out of range\n    output: {width: 0}");
}

}  // namespace
}  // namespace aolab::test

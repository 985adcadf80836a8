#include "shader/file_watcher.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

using Files = std::vector<fs::path>;

// Long enough for any change to be seen on a loaded machine; a test waits this long only on failure.
constexpr milliseconds kPatience{5000};
// How long a change that should not be reported is given to show up anyway.
constexpr milliseconds kQuietPeriod{150};

void save_in_place(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << text;
}

// As editors save: a new file renamed over the old one.
void save_by_rename(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".saving";
  std::ofstream(temporary) << text;
  fs::rename(temporary, file);
}

TEST(FileWatcher, SeesAnEditInPlaceAndASaveByRenameOfWatchedFilesOnly) {
  const fs::path folder = temp_dir();
  const fs::path edited = write_file(folder / "edited.glsl", "one");
  const fs::path renamed = write_file(folder / "renamed.glsl", "one");
  const fs::path other = write_file(folder / "other.glsl", "one");
  FileWatcher watcher;
  watcher.set_files({edited, renamed});
  EXPECT_EQ(watcher.changed(milliseconds::zero()), Files{});

  save_in_place(edited, "two");
  EXPECT_EQ(watcher.changed(kPatience), Files{edited});
  save_by_rename(renamed, "two");
  EXPECT_EQ(watcher.changed(kPatience), Files{renamed});
  save_in_place(other, "two");
  EXPECT_EQ(watcher.changed(kQuietPeriod), Files{});
}

TEST(FileWatcher, AFileDeletedAndMadeAgainIsSeenBothTimes) {
  const fs::path file = write_file(temp_dir() / "shader.frag", "one");
  FileWatcher watcher;
  watcher.set_files({file});
  fs::remove(file);
  EXPECT_EQ(watcher.changed(kPatience), Files{file});
  write_file(file, "two");
  EXPECT_EQ(watcher.changed(kPatience), Files{file});
}

TEST(FileWatcher, AFolderThatAppearsLaterIsPolledThenWatched) {
  const fs::path folder = temp_dir() / "later";
  const fs::path file = folder / "shader.frag";
  FileWatcher watcher;
  watcher.set_files({file});
  EXPECT_EQ(watcher.changed(milliseconds::zero()), Files{});
  write_file(file, "one");
  EXPECT_EQ(watcher.changed(kPatience), Files{file});
  save_by_rename(file, "two");
  EXPECT_EQ(watcher.changed(kPatience), Files{file});

  fs::remove_all(folder);
  EXPECT_EQ(watcher.changed(kPatience), Files{file});
  write_file(file, "three");
  EXPECT_EQ(watcher.changed(kPatience), Files{file});
}

TEST(FileWatcher, ReplacingTheSetForgetsTheOldFiles) {
  const fs::path folder = temp_dir();
  const fs::path old_file = write_file(folder / "old.frag", "one");
  const fs::path new_file = write_file(temp_dir() / "new.frag", "one");
  FileWatcher watcher;
  watcher.set_files({old_file});
  watcher.set_files({new_file});
  save_in_place(old_file, "two");
  EXPECT_EQ(watcher.changed(kQuietPeriod), Files{});
  save_in_place(new_file, "two");
  EXPECT_EQ(watcher.changed(kPatience), Files{new_file});
}

}  // namespace
}  // namespace aolab::test

// Atomic writes (src/io/atomic.hpp): the file under its name is the old one or the new one,
// never a part, and a failure (the writer's or the rename's) is reported and leaves no
// temporary behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic.hpp"
#include "io/h5.hpp"

namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("talus_atomic_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
int entries(const fs::path& d) {
  int n = 0;
  for (auto it = fs::directory_iterator(d); it != fs::directory_iterator(); ++it) ++n;
  return n;
}
}  // namespace

TEST(AtomicWrite, ReplacesTheFileWholeAndLeavesNoTemporary) {
  auto d = fresh_dir("replace");
  talus::write_atomic((d / "a.txt").string(), "first\n");
  talus::write_atomic((d / "a.txt").string(), "second\n");
  EXPECT_EQ(read(d / "a.txt"), "second\n");
  EXPECT_EQ(entries(d), 1);
  talus::write_atomic((d / "sub/b.txt").string(), "made\n");  // the folder is made
  EXPECT_EQ(read(d / "sub/b.txt"), "made\n");
  fs::remove_all(d);
}

TEST(AtomicWrite, AFailingWriterKeepsTheOldFile) {
  auto d = fresh_dir("writer");
  const auto p = (d / "a.txt").string();
  talus::write_atomic(p, "old\n");
  EXPECT_THROW(talus::write_atomic_with(p,
                                        [](const std::string& tmp) {
                                          std::ofstream(tmp) << "half";
                                          throw std::runtime_error("disk full");
                                        }),
               std::runtime_error);
  EXPECT_EQ(read(p), "old\n");
  EXPECT_EQ(entries(d), 1);  // the temporary is gone
  fs::remove_all(d);
}

TEST(AtomicWrite, ARenameFailureIsReportedNamingTheFile) {
  auto d = fresh_dir("rename");
  const auto p = d / "target";
  fs::create_directories(p / "occupied");  // a non-empty folder: rename(2) onto it fails
  try {
    talus::write_atomic(p.string(), "content\n");
    FAIL() << "a failed rename was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(p / "occupied"));
  EXPECT_EQ(entries(d), 1);  // the temporary is gone
  fs::remove_all(d);
}

TEST(AtomicWrite, Hdf5FilesGoThroughTheSamePath) {
  auto d = fresh_dir("h5");
  const auto p = (d / "x.h5").string();
  const double v[3] = {1, 2, 3};
  talus::h5::write_atomic(p, [&](talus::h5::File& f) { f.write("v", v, {3}); });
  EXPECT_THROW(talus::h5::write_atomic(p, [&](talus::h5::File&) { throw std::runtime_error("stop"); }),
               std::runtime_error);
  talus::h5::File f(p, false);
  double r[3] = {0, 0, 0};
  f.read("v", r);
  EXPECT_EQ(r[2], 3.0);
  EXPECT_EQ(entries(d), 1);
  fs::remove_all(d);
}

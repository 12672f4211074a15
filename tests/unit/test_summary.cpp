#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sph/atomic_file.hpp"
#include "sph/summary.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using fsi_test::read_text;
using fsi_test::TempDir;

TEST(Summary, RoundTripsThroughJsonParser) {
  TempDir dir;
  const fs::path file = dir.path() / "out" / "summary.json";
  sph::Summary summary(file);
  EXPECT_EQ(summary.json()["status"], "running");
  summary.json()["scene"] = "dam_break";
  summary.json()["end_time"] = 0.30000000000000004;
  summary.json()["steps"] = {{"advection", 1200}, {"acoustic", 9600}};
  summary.set_status_completed();
  summary.write();

  const std::string text = read_text(file);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\n  \"scene\""), std::string::npos) << "pretty printed, 2 spaces";
  const auto parsed = nlohmann::json::parse(text);
  EXPECT_EQ(parsed, summary.json());
  EXPECT_EQ(parsed["status"], "completed");
  EXPECT_EQ(parsed["end_time"].get<double>(), 0.30000000000000004);
  EXPECT_EQ(parsed["steps"]["acoustic"], 9600);
  EXPECT_FALSE(parsed.contains("abort_reason"));
}

TEST(Summary, AbortedCarriesReasonAndCompletedClearsIt) {
  TempDir dir;
  sph::Summary summary(dir.path() / "summary.json");
  summary.set_status_aborted("time step below minimum");
  summary.write();
  auto parsed = nlohmann::json::parse(read_text(summary.file()));
  EXPECT_EQ(parsed["status"], "aborted");
  EXPECT_EQ(parsed["abort_reason"], "time step below minimum");

  summary.set_status_completed();
  summary.write();
  parsed = nlohmann::json::parse(read_text(summary.file()));
  EXPECT_EQ(parsed["status"], "completed");
  EXPECT_FALSE(parsed.contains("abort_reason"));
}

TEST(Summary, InvalidUtf8DoesNotPreventWriting) {
  TempDir dir;
  sph::Summary summary(dir.path() / "summary.json");
  summary.set_status_aborted("bad \xff byte");
  EXPECT_NO_THROW(summary.write());
  EXPECT_EQ(nlohmann::json::parse(read_text(summary.file()))["status"], "aborted");
}

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path file = dir.path() / "sub" / "f.txt";
  sph::write_file_atomically(file, "first");
  sph::write_file_atomically(file, "second");
  EXPECT_EQ(read_text(file), "second");
  EXPECT_FALSE(fs::exists(fs::path(file.string() + ".tmp")));
}

TEST(AtomicFile, FailureNamesPath) {
  TempDir dir;
  const fs::path blocker = dir.path() / "plain_file";
  sph::write_file_atomically(blocker, "x");
  try {
    sph::write_file_atomically(blocker / "child.txt", "y");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plain_file"), std::string::npos) << e.what();
  }
}

}  // namespace

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "sph/progress_line.hpp"

namespace {

TEST(FormatEngineering, ThreeSignificantDigitsWithPrefix) {
  EXPECT_EQ(sph::format_engineering(1.234e-5, "s"), "12.3 us");
  EXPECT_EQ(sph::format_engineering(1e-3, "s"), "1.00 ms");
  EXPECT_EQ(sph::format_engineering(4.56e-7, "s"), "456 ns");
  EXPECT_EQ(sph::format_engineering(9.9971e-4, "s"), "1.00 ms");  // rounds up across a prefix
  EXPECT_EQ(sph::format_engineering(12.0, "s"), "12.0 s");
  EXPECT_EQ(sph::format_engineering(2500.0, "Pa"), "2.50 kPa");
  EXPECT_EQ(sph::format_engineering(-3.3e-6, "s"), "-3.30 us");
  EXPECT_EQ(sph::format_engineering(0.0, "s"), "0 s");
}

TEST(FormatDuration, Ranges) {
  EXPECT_EQ(sph::format_duration(4.23), "4.2s");
  EXPECT_EQ(sph::format_duration(37.4), "37s");
  EXPECT_EQ(sph::format_duration(83.0), "1m23s");
  EXPECT_EQ(sph::format_duration(605.0), "10m05s");
  EXPECT_EQ(sph::format_duration(59.7), "1m00s");
  EXPECT_EQ(sph::format_duration(2 * 3600.0 + 5 * 60.0), "2h05m");
  EXPECT_EQ(sph::format_duration(3 * 86400.0 + 4 * 3600.0), "3d04h");
  EXPECT_EQ(sph::format_duration(-1.0), "--");
}

TEST(FormatProgress, EtaFromSimulatedTimeRate) {
  // A quarter of the way after 20 s: 60 s to go.
  EXPECT_EQ(sph::format_progress(0.25, 1.0, 20.0, 1.234e-5, "acoustic"),
            "t 0.25 / 1 s | 25.0% | wall 20s | ETA 1m00s | dt 12.3 us (acoustic)");
  EXPECT_EQ(sph::format_progress(0.5, 2.0, 83.0, 1e-3, "viscous"),
            "t 0.5 / 2 s | 25.0% | wall 1m23s | ETA 4m09s | dt 1.00 ms (viscous)");
}

TEST(FormatProgress, StartAndEnd) {
  EXPECT_EQ(sph::format_progress(0.0, 1.0, 0.0, 1e-4, ""),
            "t 0 / 1 s | 0.0% | wall 0.0s | ETA -- | dt 100 us");
  EXPECT_EQ(sph::format_progress(1.0, 1.0, 10.0, 1e-4, "cfl"),
            "t 1 / 1 s | 100.0% | wall 10s | ETA 0.0s | dt 100 us (cfl)");
}

TEST(ProgressLine, InteractiveRewritesAndClearsLeftovers) {
  std::ostringstream out;
  {
    sph::ProgressLine line(1.0, out, /*interactive=*/true, /*interval_s=*/0.0);
    line.update(0.5, 1.234e-5, "acoustic_and_long_name");
    line.update(0.6, 1.234e-5, "cfl");
    line.finish();
    line.finish();  // idempotent
  }
  const std::string s = out.str();
  ASSERT_EQ(s.front(), '\r');
  EXPECT_EQ(s.back(), '\n');
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
  const auto second = s.find('\r', 1);
  ASSERT_NE(second, std::string::npos);
  const std::string first_line = s.substr(1, second - 1);
  std::string rest = s.substr(second + 1);
  rest.pop_back();  // the final newline
  EXPECT_EQ(rest.size(), first_line.size()) << "shorter line must be padded with blanks";
  EXPECT_NE(rest.find("(cfl)   "), std::string::npos);
}

TEST(ProgressLine, NonInteractivePrintsRarely) {
  std::ostringstream out;
  sph::ProgressLine line(1.0, out, /*interactive=*/false, /*interval_s=*/3600.0);
  for (int i = 1; i <= 1000; ++i) line.update(i * 1e-3, 1e-3, "cfl");
  const std::string early = out.str();
  EXPECT_EQ(early.find('\r'), std::string::npos);
  EXPECT_EQ(std::count(early.begin(), early.end(), '\n'), 1);  // the first update
  line.finish();
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 2);  // plus the final state
  EXPECT_NE(s.find("t 1 / 1 s | 100.0%"), std::string::npos);
}

}  // namespace

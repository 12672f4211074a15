#include <gtest/gtest.h>

#include <thread>

#include "sph/stage_timers.hpp"

namespace {

using namespace std::chrono_literals;

TEST(StageTimers, ScopesAccumulate) {
  sph::StageTimers timers;
  {
    auto scope = timers.scope("neighbour_search");
    std::this_thread::sleep_for(10ms);
  }
  const double once = timers.seconds("neighbour_search");
  EXPECT_GE(once, 0.009);
  {
    auto scope = timers.scope("neighbour_search");
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GE(timers.seconds("neighbour_search"), once + 0.009);
}

TEST(StageTimers, StopEndsMeasurementOnce) {
  sph::StageTimers timers;
  {
    auto scope = timers.scope("a");
    scope.stop();
    const double after_stop = timers.seconds("a");
    std::this_thread::sleep_for(10ms);
    scope.stop();
    EXPECT_EQ(timers.seconds("a"), after_stop);
  }
  EXPECT_LT(timers.seconds("a"), 0.009);  // destructor added nothing more
}

TEST(StageTimers, InsertionOrderAndJson) {
  sph::StageTimers timers;
  { auto s = timers.scope("zeta"); }
  timers.add("alpha", 1.5);
  { auto s = timers.scope("mid"); }
  timers.add("alpha", 0.25);

  const auto all = timers.all();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].first, "zeta");
  EXPECT_EQ(all[1].first, "alpha");
  EXPECT_EQ(all[2].first, "mid");
  EXPECT_EQ(all[1].second, 1.75);
  EXPECT_EQ(timers.seconds("never"), 0.0);

  const auto j = timers.to_json();
  EXPECT_EQ(j.size(), 3u);
  EXPECT_EQ(j["alpha"].get<double>(), 1.75);
  EXPECT_GE(j["zeta"].get<double>(), 0.0);
}

TEST(StageTimers, MovedScopeCountsOnce) {
  sph::StageTimers timers;
  {
    auto outer = timers.scope("s");
    auto moved = std::move(outer);
    std::this_thread::sleep_for(10ms);
  }
  const double s = timers.seconds("s");
  EXPECT_GE(s, 0.009);
  EXPECT_LT(s, 0.5);  // generous: only guards against counting twice from a bogus start
}

}  // namespace

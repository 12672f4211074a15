// The time-step policy's promises (DESIGN.md, "The time-step handshake"): no grant above any
// participant's limit, exact landing on output and end times, right sub-step counts, and
// windows that tile the run without gaps, also over long random sequences of proposals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupler/step_policy.hpp"

using coupler::PolicyConfig;
using coupler::RoleProposal;
using coupler::Scheme;
using coupler::StepPolicy;
using coupler::WindowGrant;

namespace {

std::vector<RoleProposal> proposals(double fluid, double solid) {
  return {{"fluid", fluid, "acoustic"}, {"solid", solid, "solid_acoustic"}};
}

PolicyConfig config(Scheme scheme, double end, double output) {
  PolicyConfig c;
  c.scheme = scheme;
  c.end_time = end;
  c.output_interval = output;
  return c;
}

}  // namespace

TEST(StepPolicy, LockstepTakesTheSmallerProposal) {
  StepPolicy policy(config(Scheme::lockstep, 1.0, 0.0));
  const WindowGrant g = policy.next(proposals(1e-3, 4e-4));
  EXPECT_DOUBLE_EQ(g.dt, 4e-4);
  EXPECT_EQ(g.solid_substeps, 1);
  EXPECT_EQ(g.limited_by, "solid");
  EXPECT_EQ(g.criterion, "solid_acoustic");
  EXPECT_FALSE(g.is_final);
}

TEST(StepPolicy, SubcycledWindowIsTheFluidStepWithEnoughSolidSubsteps) {
  StepPolicy policy(config(Scheme::subcycled, 1.0, 0.0));
  const WindowGrant g = policy.next(proposals(1e-3, 3e-4));
  EXPECT_DOUBLE_EQ(g.dt, 1e-3);
  EXPECT_EQ(g.solid_substeps, 4);  // ceil(1e-3 / 3e-4)
  EXPECT_EQ(g.substeps_for("solid"), 4);
  EXPECT_EQ(g.substeps_for("fluid"), 1);
  EXPECT_EQ(g.limited_by, "fluid");
  const WindowGrant h = policy.next(proposals(1e-3, 2e-3));
  EXPECT_EQ(h.solid_substeps, 1);
}

TEST(StepPolicy, SubstepsAreExactAtTheBoundary) {
  EXPECT_EQ(coupler::substeps_within(1.0, 0.25), 4);
  EXPECT_EQ(coupler::substeps_within(0.3, 0.1), 3);  // 0.3 / 0.1 rounds to 2.9999999999999996
  EXPECT_EQ(coupler::substeps_within(1.0, 1.0), 1);
  EXPECT_EQ(coupler::substeps_within(1.0, 2.0), 1);
  for (int n = 1; n < 200; ++n) {
    const double limit = 0.1 / n;
    const int k = coupler::substeps_within(0.1, limit);
    EXPECT_LE(0.1 / k, limit);
    if (k > 1) {
      EXPECT_GT(0.1 / (k - 1), limit);
    }
  }
}

TEST(StepPolicy, LandsExactlyOnOutputTimesAndTheEnd) {
  StepPolicy policy(config(Scheme::lockstep, 0.1, 0.03));
  std::vector<double> outputs;
  WindowGrant g;
  do {
    g = policy.next(proposals(0.007, 0.011));
    if (g.is_output_time) outputs.push_back(g.end);
  } while (!g.is_final);
  ASSERT_EQ(outputs.size(), 3u);
  EXPECT_EQ(outputs[0], 0.03);
  EXPECT_EQ(outputs[1], 2 * 0.03);
  EXPECT_EQ(outputs[2], 3 * 0.03);
  EXPECT_EQ(g.end, 0.1);
  EXPECT_EQ(policy.time(), 0.1);
  EXPECT_TRUE(policy.finished());
  EXPECT_THROW(policy.next(proposals(0.007, 0.011)), std::logic_error);
}

TEST(StepPolicy, FinalOutputCoincidingWithTheEndIsBoth) {
  StepPolicy policy(config(Scheme::subcycled, 0.3, 0.1));  // 3 * 0.1 != 0.3 in doubles
  WindowGrant g;
  int outputs = 0;
  do {
    g = policy.next(proposals(0.04, 0.01));
    outputs += g.is_output_time ? 1 : 0;
  } while (!g.is_final);
  EXPECT_EQ(outputs, 3);
  EXPECT_TRUE(g.is_output_time);
  EXPECT_EQ(g.end, 0.3);
}

TEST(StepPolicy, NoSliverBeforeALanding) {
  // 0.0105 left with a limit of 0.01: two halves, not 0.01 + 0.0005.
  StepPolicy policy(config(Scheme::lockstep, 0.0105, 0.0));
  const WindowGrant a = policy.next(proposals(0.01, 0.01));
  const WindowGrant b = policy.next(proposals(0.01, 0.01));
  EXPECT_NEAR(a.dt, 0.00525, 1e-15);
  EXPECT_TRUE(b.is_final);
  EXPECT_EQ(b.end, 0.0105);
  EXPECT_EQ(a.limited_by, "end_time");
}

TEST(StepPolicy, RejectsUnusableProposals) {
  StepPolicy policy(config(Scheme::lockstep, 1.0, 0.0));
  EXPECT_THROW(policy.next(proposals(0.0, 1e-3)), std::invalid_argument);
  EXPECT_THROW(policy.next(proposals(NAN, 1e-3)), std::invalid_argument);
  EXPECT_THROW(policy.next(proposals(1e-3, INFINITY)), std::invalid_argument);
  EXPECT_THROW(policy.next({}), std::invalid_argument);
  StepPolicy sub(config(Scheme::subcycled, 1.0, 0.0));
  EXPECT_THROW(sub.next({{"solid", 1e-3, "x"}}), std::invalid_argument);
  EXPECT_THROW(StepPolicy(config(Scheme::lockstep, 0.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(coupler::parse_scheme("sometimes"), std::invalid_argument);
}

TEST(StepPolicy, MaxWindowCapsTheGrant) {
  PolicyConfig c = config(Scheme::lockstep, 1.0, 0.0);
  c.max_window = 1e-4;
  StepPolicy policy(c);
  const WindowGrant g = policy.next(proposals(1e-3, 1e-3));
  EXPECT_DOUBLE_EQ(g.dt, 1e-4);
  EXPECT_EQ(g.limited_by, "max_window");
}

TEST(StepPolicy, SummaryReportsWhoLimitedTheStep) {
  StepPolicy policy(config(Scheme::lockstep, 1.0, 0.0));
  policy.next(proposals(1e-3, 2e-3));
  policy.next(proposals(1e-3, 2e-3));
  policy.next(proposals(3e-3, 2e-3));
  const auto j = policy.summary();
  EXPECT_EQ(j["windows"], 3);
  EXPECT_EQ(j["limited_by"]["fluid/acoustic"]["windows"], 2);
  EXPECT_NEAR(j["limited_by"]["solid/solid_acoustic"]["share"].get<double>(), 1.0 / 3, 1e-12);
}

// Many random runs: every promise checked on every window.
class RandomProposals : public ::testing::TestWithParam<Scheme> {};

TEST_P(RandomProposals, EveryWindowKeepsEveryPromise) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> log_dt(-6.0, -2.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int run = 0; run < 200; ++run) {
    const double end = 0.01 + 0.2 * unit(rng);
    const double output = unit(rng) < 0.2 ? 0.0 : end / (1.0 + std::floor(20 * unit(rng)));
    StepPolicy policy(config(GetParam(), end, output));
    double t = 0.0;
    std::size_t next_output = 1;
    std::uint64_t window = 0;
    for (;;) {
      // Fluid and solid limits that wander, sometimes by orders of magnitude.
      const double fluid = std::pow(10.0, log_dt(rng) * 0.5 - 1.5);
      const double solid = std::pow(10.0, log_dt(rng));
      const WindowGrant g = policy.next(proposals(fluid, solid));
      ASSERT_EQ(g.window, window++);
      ASSERT_EQ(g.start, t) << "windows must tile the run without gaps";
      ASSERT_GT(g.dt, 0.0);
      ASSERT_LE(g.dt, fluid) << "never above the fluid's limit";
      if (GetParam() == Scheme::lockstep) {
        ASSERT_LE(g.dt, solid);
        ASSERT_EQ(g.solid_substeps, 1);
      } else {
        ASSERT_LE(g.dt / g.solid_substeps, solid) << "each solid sub-step within its limit";
        ASSERT_EQ(g.solid_substeps, coupler::substeps_within(g.dt, solid));
        if (g.solid_substeps > 1) {
          ASSERT_GT(g.dt / (g.solid_substeps - 1), solid);
        }
      }
      // Never step over an output time; land on it bit-exactly.
      if (output > 0.0) {
        const double out_time = next_output * output;
        if (out_time < end - 1e-9 * output) {
          ASSERT_LE(g.end, out_time);
          if (g.is_output_time) {
            ASSERT_EQ(g.end, out_time);
            ++next_output;
          }
        }
      }
      t = g.end;
      ASSERT_LE(t, end);
      if (g.is_final) break;
      ASSERT_LT(window, 2'000'000u);
    }
    ASSERT_EQ(t, end) << "lands bit-exactly on the end time";
    if (output > 0.0) {
      const auto expected = static_cast<std::size_t>(std::llround(end / output));
      ASSERT_GE(next_output, expected) << "no output time skipped";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, RandomProposals,
                         ::testing::Values(Scheme::lockstep, Scheme::subcycled),
                         [](const auto& info) {
                           return std::string(coupler::to_string(info.param));
                         });

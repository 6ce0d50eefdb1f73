// Requirement: a study judges whether its refinement series converges before it reports errors
// against a reference taken from its own runs (src/app/convergence.hpp: successive differences,
// or errors against a known limit, must shrink over the series; the observed order of the
// finest triple must lie in [p/2, 2p] when an order p and ratio r are given). Synthetic series
// whose answer is known; the observed orders are exact for these series up to rounding, so
// they are compared to 1e-9.
#include <gtest/gtest.h>

#include <cmath>

#include "app/convergence.hpp"

using grip::assess_convergence;
using grip::Convergence;

namespace {

// q_i = q_inf + C h_i^p, h_i = h_0 / r^i
std::vector<double> series(double q_inf, double C, double p, double r, int n) {
  std::vector<double> q;
  for (int i = 0; i < n; ++i) q.push_back(q_inf + C * std::pow(std::pow(r, -i), p));
  return q;
}

// Requirement: with an analytic limit of stated relative uncertainty u, errors at or below
// u |limit| count as zero: a finest run within the reference's uncertainty (whose "observed
// order" is noise of the reference) does not fail the order check; the finest order above it
// decides, and an error that grows above the uncertainty still fails.
TEST(Convergence, ErrorsWithinTheReferencesUncertaintyCountAsZero) {
  const std::vector<double> q = {1.04, 1.01, 1.00005};  // errors 4e-2, 1e-2, 5e-5 against 1
  const Convergence strict = assess_convergence(q, 1.0, 2.0, 2.0);
  EXPECT_EQ(strict.verdict, Convergence::Verdict::not_converged) << strict.reason;
  EXPECT_NEAR(strict.observed_order[2], std::log2(1e-2 / 5e-5), 1e-9);
  const Convergence within = assess_convergence(q, 1.0, 2.0, 2.0, 1e-3);
  EXPECT_EQ(within.verdict, Convergence::Verdict::converged) << within.reason;
  EXPECT_NEAR(within.observed_order[1], 2.0, 1e-9);
  EXPECT_TRUE(std::isnan(within.observed_order[2]));
  EXPECT_NE(within.reason.find("within the reference's uncertainty"), std::string::npos);
  const Convergence grows = assess_convergence({1.04, 1.001, 1.005}, 1.0, 2.0, 2.0, 1e-3);
  EXPECT_EQ(grows.verdict, Convergence::Verdict::not_converged) << grows.reason;
}

}  // namespace

TEST(Convergence, SecondOrderSeriesIsConvergedWithObservedOrderTwo) {
  const Convergence c = assess_convergence(series(5.0, 0.3, 2.0, 2.0, 5), NAN, 2.0, 2.0);
  EXPECT_EQ(c.verdict, Convergence::Verdict::converged) << c.reason;
  ASSERT_EQ(c.observed_order.size(), 5u);
  // differences: defined at the middle runs 1 ... n-2
  EXPECT_TRUE(std::isnan(c.observed_order[0]));
  EXPECT_TRUE(std::isnan(c.observed_order[4]));
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(c.observed_order[i], 2.0, 1e-9) << i;
  EXPECT_STREQ(grip::verdict_name(c.verdict), "yes");
}

TEST(Convergence, KnownLimitUsesTheErrors) {
  const Convergence c = assess_convergence(series(5.0, -0.3, 2.0, 2.0, 4), 5.0, 2.0, 2.0);
  EXPECT_EQ(c.verdict, Convergence::Verdict::converged) << c.reason;
  EXPECT_TRUE(std::isnan(c.observed_order[0]));
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(c.observed_order[i], 2.0, 1e-9) << i;
  // the same values against a wrong limit: the errors stop shrinking at the finest runs
  const Convergence w = assess_convergence(series(5.0, -0.3, 2.0, 2.0, 4), 5.01, 2.0, 2.0);
  EXPECT_EQ(w.verdict, Convergence::Verdict::not_converged) << w.reason;
}

TEST(Convergence, OscillatingSeriesIsNotConverged) {
  const Convergence c = assess_convergence({1.1, 0.9, 1.1, 0.9, 1.1}, NAN, 2.0, 2.0);
  EXPECT_EQ(c.verdict, Convergence::Verdict::not_converged);
  EXPECT_NE(c.reason.find("do not shrink at run 1"), std::string::npos) << c.reason;
  EXPECT_NEAR(c.observed_order[1], 0.0, 1e-12);  // equal differences: order 0
  EXPECT_STREQ(grip::verdict_name(c.verdict), "no");
  // without an order either: the differences alone decide
  EXPECT_EQ(assess_convergence({1.1, 0.9, 1.1, 0.9}, NAN, NAN, NAN).verdict,
            Convergence::Verdict::not_converged);
}

TEST(Convergence, DivergingSeriesIsNotConverged) {
  const Convergence c = assess_convergence({1.0, 2.0, 4.0, 8.0}, NAN, 1.0, 2.0);
  EXPECT_EQ(c.verdict, Convergence::Verdict::not_converged);
  EXPECT_NEAR(c.observed_order[1], -1.0, 1e-12);
  // shrinking at first, growing at the fine end
  EXPECT_EQ(assess_convergence({1.0, 1.5, 1.7, 1.8, 2.0}, NAN, NAN, NAN).verdict,
            Convergence::Verdict::not_converged);
}

TEST(Convergence, ObservedOrderFarFromTheAssumedOne) {
  // first order against an assumed 2: 1 lies on the bound of [1, 4], which is inclusive;
  // against an assumed 3 it is outside [1.5, 6]
  EXPECT_EQ(assess_convergence(series(0.0, 1.0, 1.0, 2.0, 4), NAN, 2.0, 2.0).verdict,
            Convergence::Verdict::converged);
  const Convergence c = assess_convergence(series(0.0, 1.0, 1.0, 2.0, 4), NAN, 3.0, 2.0);
  EXPECT_EQ(c.verdict, Convergence::Verdict::not_converged);
  EXPECT_NE(c.reason.find("outside [1.5, 6]"), std::string::npos) << c.reason;
  // far faster than assumed: differences 0.5, 0.25, 1e-4 (order 11.3 at the finest triple)
  EXPECT_EQ(assess_convergence({1.0, 0.5, 0.25, 0.2499}, NAN, 1.0, 2.0).verdict,
            Convergence::Verdict::not_converged);
}

TEST(Convergence, OnlyTheFinestTripleDecidesTheOrder) {
  // the heated-strip column refinement of docs/studies.md: the coarsest run overshoots, the
  // differences shrink (0.38, 0.037, 0.020, 0.0055), observed orders 3.36, 0.88, 1.85
  const std::vector<double> q = {5.5141712, 5.1363242, 5.1730474, 5.1930221, 5.1985601};
  const Convergence c = assess_convergence(q, NAN, 2.0, 2.0);
  EXPECT_EQ(c.verdict, Convergence::Verdict::converged) << c.reason;
  EXPECT_NEAR(c.observed_order[1], 3.363, 1e-3);
  EXPECT_NEAR(c.observed_order[2], 0.879, 1e-3);
  EXPECT_NEAR(c.observed_order[3], 1.850, 1e-3);
}

TEST(Convergence, UndeterminedFailedAndExact) {
  // two runs give one difference
  const Convergence two = assess_convergence({1.0, 1.1}, NAN, 1.0, 2.0);
  EXPECT_EQ(two.verdict, Convergence::Verdict::undetermined);
  EXPECT_STREQ(grip::verdict_name(two.verdict), "unknown");
  // with a known limit two runs are enough
  EXPECT_EQ(assess_convergence({1.2, 1.1}, 1.0, NAN, NAN).verdict, Convergence::Verdict::converged);
  // a failed run
  EXPECT_EQ(assess_convergence({1.0, NAN, 1.1}, NAN, NAN, NAN).verdict,
            Convergence::Verdict::not_converged);
  // a quantity that does not change (to round-off): converged, no observed order
  const Convergence same = assess_convergence({2.0, 2.0 + 1e-14, 2.0, 2.0}, NAN, 2.0, 2.0);
  EXPECT_EQ(same.verdict, Convergence::Verdict::converged) << same.reason;
  for (double p : same.observed_order) EXPECT_TRUE(std::isnan(p));
  // no longer changing after a change: converged; changing again after agreeing: not
  EXPECT_EQ(assess_convergence({1.0, 2.0, 2.0, 2.0}, NAN, NAN, NAN).verdict,
            Convergence::Verdict::converged);
  EXPECT_EQ(assess_convergence({2.0, 2.0, 2.0, 2.5}, NAN, NAN, NAN).verdict,
            Convergence::Verdict::not_converged);
}

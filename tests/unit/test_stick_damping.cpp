// Requirement: the elastic stick of the friction model as a spring-dashpot. One face of four
// nodes of mass m held at a fixed penetration (N per node constant) is set moving sideways and
// integrated by central differences against the contact forces alone:
//  - in stick each node is the oscillator m x'' + c_t x' + k_t x = 0 with k_t = mu N / gamma
//    and c_t = 2 xi sqrt(k_t m): the period 2 pi / (w sqrt(1 - xi^2)) and the logarithmic
//    decrement 2 pi xi / sqrt(1 - xi^2) of the measured peaks against these values;
//  - without stick damping the oscillation keeps its amplitude (energy kept to O((w dt)^2));
//  - in sliding the tangential force is mu N, the damping adds nothing beyond it;
//  - at a penetration beyond gamma / mu the stick spring is the normal penalty k_s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "contact/contact_pair.hpp"
#include "tests/support/record.hpp"

namespace {

struct FaceRun {
  std::vector<double> t, x, ft;  // time, tangential displacement of node 0, its force
  double gamma = 0, kt = 0, muN = 0, m = 0;
};

// four nodes of mass m on a unit face pressed 1e-4 into z = 0, initial velocity v0 along x
FaceRun run_face(double xi, double v0, int steps_per_period, double periods, double pen = 1e-4) {
  const double m = 1e-3, mu = 0.8;
  std::vector<double> x0 = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::vector<double> u(12, 0.0), v(12, 0.0), f(12, 0.0), mass(4, m);
  for (int a = 0; a < 4; ++a) u[3 * a + 2] = -pen, v[3 * a] = v0;
  grip::RigidSurface road;  // plane z = 0, normal +z, at rest
  grip::ContactParams p;
  p.pcam = false;
  p.law.mu0 = mu;  // k = 0: mu does not depend on the pressure
  p.stick_damping = xi;
  auto identity = [](double*, int) {};
  grip::ContactPair pair({{0, 1, 2, 3}}, {1e6}, x0.data(), mass.data(), 4, 4, road, p, identity);
  FaceRun r;
  r.m = m;
  r.gamma = p.elastic_slip * 1.0;                    // unit face: characteristic length 1
  const double N = p.penalty_scale * 1e6 / 4 * pen;  // k_s = penalty_scale k_f / 4 per node
  r.muN = mu * N;
  r.kt = std::min(r.muN / r.gamma, N / pen);  // the stick spring is kept below k_s
  const double w = std::sqrt(r.kt / m);
  const double dt = 2 * M_PI / w / steps_per_period;
  const int n = static_cast<int>(periods * steps_per_period);
  // v holds v(n - 1/2); the first force uses the slip of the step before t = 0 (none)
  double dt_prev = 0;
  for (int k = 0; k <= n; ++k) {
    std::fill(f.begin(), f.end(), 0.0);
    pair.apply(x0.data(), u.data(), v.data(), dt_prev, k * dt, nullptr, f.data(), identity);
    r.t.push_back(k * dt);
    r.x.push_back(u[0]);
    r.ft.push_back(f[0]);
    for (int a = 0; a < 4; ++a) {
      // tangential motion only: the normal position is held (u_z fixed)
      v[3 * a] += dt * f[3 * a] / m;
      v[3 * a + 1] += dt * f[3 * a + 1] / m;
      u[3 * a] += dt * v[3 * a];
      u[3 * a + 1] += dt * v[3 * a + 1];
    }
    dt_prev = dt;
  }
  return r;
}

// successive positive peaks of x (parabolic interpolation of the sampled maxima)
std::vector<std::pair<double, double>> peaks(const FaceRun& r) {
  std::vector<std::pair<double, double>> out;
  for (size_t k = 1; k + 1 < r.x.size(); ++k) {
    const double a = r.x[k - 1], b = r.x[k], c = r.x[k + 1];
    if (b > a && b >= c && b > 0) {
      const double den = a - 2 * b + c;
      const double s = den != 0 ? 0.5 * (a - c) / den : 0.0;
      const double h = r.t[1] - r.t[0];
      out.push_back({r.t[k] + s * h, b - 0.25 * (a - c) * s});
    }
  }
  return out;
}

TEST(StickDamping, DampedOscillatorInStick) {
  for (double xi : {0.03, 0.1, 0.3}) {
    // v0 small: the amplitude v0 / w stays below a tenth of gamma, the node never slides
    FaceRun probe = run_face(xi, 0.0, 200, 1);
    const double w = std::sqrt(probe.kt / probe.m);
    FaceRun r = run_face(xi, 0.1 * probe.gamma * w, 200, 6);
    const auto pk = peaks(r);
    ASSERT_GE(pk.size(), 4u) << xi;
    for (double x : r.x) ASSERT_LT(std::abs(x), probe.gamma);  // stick throughout
    const double period = (pk.back().first - pk.front().first) / (pk.size() - 1);
    const double delta = std::log(pk.front().second / pk.back().second) / (pk.size() - 1);
    // the scheme: the dashpot takes the velocity of the half step before, so
    //   x(n+1) = (2 - (w h)^2 - 2 xi w h) x(n) - (1 - 2 xi w h) x(n-1),
    // whose roots r exp(+-i theta) give the discrete period 2 pi h / theta and decrement
    // -(2 pi / theta) ln r; they tend to the oscillator's as O(xi w h)
    const double h = r.t[1] - r.t[0], wh = w * h;
    const double a1 = 2 - wh * wh - 2 * xi * wh, a0 = 1 - 2 * xi * wh;
    const double theta = std::acos(a1 / (2 * std::sqrt(a0)));
    const double period_d = 2 * M_PI * h / theta,
                 delta_d = -(2 * M_PI / theta) * std::log(std::sqrt(a0));
    const double e_period = std::abs(period / period_d - 1),
                 e_delta = std::abs(delta / delta_d - 1);
    // against the scheme: the peaks' parabolic interpolation, 1e-6 of a period here: 1e-5
    EXPECT_LT(e_period, 1e-5) << xi;
    EXPECT_LT(e_delta, 1e-5) << xi;
    // against the oscillator: at 200 steps a period the lag gives xi w h / 2 = 0.5 % at
    // xi = 0.3 in the period; tolerance 1 % for both
    const double wd = w * std::sqrt(1 - xi * xi);
    const double delta_exact = 2 * M_PI * xi / std::sqrt(1 - xi * xi);
    const double c_period = std::abs(period * wd / (2 * M_PI) - 1);
    const double c_delta = std::abs(delta / delta_exact - 1);
    EXPECT_LT(c_period, 0.01) << xi;
    EXPECT_LT(c_delta, 0.01) << xi;
    char tag[16];
    std::snprintf(tag, sizeof tag, "%.2g", xi);
    grip::test::record("stick damping", std::string("period / scheme's - 1, xi = ") + tag, e_period,
                       1e-5);
    grip::test::record("stick damping", std::string("log decrement / scheme's - 1, xi = ") + tag,
                       e_delta, 1e-5);
    grip::test::record("stick damping",
                       std::string("period / 2 pi (w sqrt(1 - xi^2))^-1 - 1, xi = ") + tag,
                       c_period, 0.01);
    grip::test::record("stick damping",
                       std::string("log decrement / (2 pi xi / sqrt(1 - xi^2)) - 1, xi = ") + tag,
                       c_delta, 0.01);
  }
}

TEST(StickDamping, UndampedStickKeepsItsAmplitude) {
  FaceRun probe = run_face(0.0, 0.0, 200, 1);
  const double w = std::sqrt(probe.kt / probe.m);
  FaceRun r = run_face(0.0, 0.1 * probe.gamma * w, 200, 6);
  const auto pk = peaks(r);
  ASSERT_GE(pk.size(), 5u);
  // amplitude v0 / w (the central difference's amplitude error is O((w dt)^2) = 1e-3)
  const double a0 = 0.1 * probe.gamma;
  for (const auto& q : pk) EXPECT_NEAR(q.second, a0, 2e-3 * a0);
}

TEST(StickDamping, SlidingForceIsMuN) {
  // v0 far above gamma w: the node slides; with xi = 0.3 the tangential force stays mu N
  FaceRun probe = run_face(0.3, 0.0, 200, 1);
  const double w = std::sqrt(probe.kt / probe.m);
  FaceRun r = run_face(0.3, 50 * probe.gamma * w, 200, 2);
  double worst = 0;
  for (size_t k = 1; k < 20; ++k) {
    EXPECT_LE(std::abs(r.ft[k]), probe.muN * (1 + 1e-12)) << k;
    worst = std::max(worst, std::abs(std::abs(r.ft[k]) / probe.muN - 1));
  }
  // after the first step (the elastic slip fills to gamma at once) the force is mu N
  EXPECT_LT(worst, 1e-9);
}

TEST(StickDamping, StickSpringKeptBelowThePenalty) {
  // penetration 1e-2 of the unit face at mu = 0.8: mu N / gamma would be 1.6 k_s; the stick
  // spring is k_s, so the undamped stick period is 2 pi sqrt(m / k_s) (the normal penalty's)
  const double pen = 1e-2;
  FaceRun probe = run_face(0.0, 0.0, 200, 1, pen);
  const double ks = 10.0 * 1e6 / 4;  // penalty_scale k_f / 4
  const double w = std::sqrt(ks / probe.m);
  // amplitude a tenth of the elastic slip at the bound, mu pen
  FaceRun r = run_face(0.0, 0.1 * 0.8 * pen * w, 200, 6, pen);
  const auto pk = peaks(r);
  ASSERT_GE(pk.size(), 5u);
  const double period = (pk.back().first - pk.front().first) / (pk.size() - 1);
  // the central difference's period at w h = 2 pi / 200: 2 pi h / acos(1 - (w h)^2 / 2)
  const double h = r.t[1] - r.t[0];
  const double period_d = 2 * M_PI * h / std::acos(1 - 0.5 * (w * h) * (w * h));
  EXPECT_NEAR(period / period_d, 1.0, 1e-5);
}

}  // namespace

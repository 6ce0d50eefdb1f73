// Prony-series viscoelasticity (docs/theory.md section 2b) against the closed forms of linear
// viscoelasticity, on one hex8 element of every formulation under a homogeneous simple shear
// (every formulation is exact for a homogeneous deformation: the hourglass modes are zero).
//
// Material: neo-Hookean, C10 = 0.5 MPa (G0 = 1 MPa instantaneous), K = 50 MPa, with the
// three-term series g = (0.3, 0.2, 0.1), tau = (1e-3, 1e-2, 1e-1) s: G_inf = 0.4 G0. Shear
// amplitude 1e-4, where the finite-strain model is linear to ~1e-8 (the neo-Hookean shear
// stress is exactly G gamma; the referential Q_i and the DEV projection differ from the linear
// theory by O(gamma^2)). The tolerances (1 %, as required) therefore measure the model and its
// update, not a linearisation; the measured errors are printed and are far smaller.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "input/json_tree.hpp"
#include "physics/element_block.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kG0 = 1.0e6, kGamma = 1e-4;
constexpr double kPi = 3.14159265358979323846;

grip::Prony series() {
  grip::Prony p;
  p.n = 3;
  const double g[3] = {0.3, 0.2, 0.1}, tau[3] = {1e-3, 1e-2, 1e-1};
  for (int i = 0; i < 3; ++i) p.g[i] = g[i], p.tau[i] = tau[i];
  return p;
}

// unit cube, nodes in the grip/Abaqus order
const double kX0[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

grip::ElementBlock cube(grip::Formulation form, const grip::Prony& p) {
  grip::ElementParams ep;
  ep.formulation = form;
  ep.bv_linear = ep.bv_quadratic = 0.0;  // no bulk viscosity: the stress is the material's
  return grip::ElementBlock({{0, 1, 2, 3, 4, 5, 6, 7}}, &kX0[0][0], grip::NeoHookean{0.5e6, 50e6},
                            ep, p);
}

// Drives the element through x = A(t) X (A: a 3x3 map in time); after every step calls
// sample(t, cauchy xx yy zz xy yz xz, dissipated energy of the step).
struct Driver {
  grip::ElementBlock block;
  std::vector<double> u = std::vector<double>(24), v = std::vector<double>(24),
                      f = std::vector<double>(24);
  double t = 0;
  explicit Driver(grip::Formulation form) : block(cube(form, series())) {}
  template <class Map>
  double step(double dt, Map A, double* sig) {
    double M[9];
    t += dt;
    A(t, M);
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) {
        double x = 0;
        for (int j = 0; j < 3; ++j) x += M[3 * i + j] * kX0[a][j];
        const double un = x - kX0[a][i];
        v[3 * a + i] = dt > 0 ? (un - u[3 * a + i]) / dt : 0.0;
        u[3 * a + i] = un;
      }
    std::fill(f.begin(), f.end(), 0.0);
    const grip::ElementStepResult r = block.internal_forces(u.data(), v.data(), f.data(), true, dt);
    double W;
    block.element_fields(u.data(), sig, &W);
    return r.viscoelastic_dissipation;
  }
};

// simple shear x = X + gamma(t) Z e_x
auto shear(double (*gamma)(double)) {
  return [gamma](double t, double* M) {
    const double A[9] = {1, 0, gamma(t), 0, 1, 0, 0, 0, 1};
    std::copy(A, A + 9, M);
  };
}

const char* name(grip::Formulation f) {
  switch (f) {
    case grip::Formulation::Reduced:
      return "reduced";
    case grip::Formulation::Full:
      return "full";
    case grip::Formulation::Fbar:
      return "fbar";
    case grip::Formulation::AssumedStrain:
      return "assumed_strain";
    case grip::Formulation::OnePointFbar:
      return "one_point_fbar";
  }
  return "";
}

constexpr grip::Formulation kForms[] = {grip::Formulation::Reduced, grip::Formulation::Full,
                                        grip::Formulation::Fbar, grip::Formulation::AssumedStrain,
                                        grip::Formulation::OnePointFbar};

// (a) Stress relaxation after a linear ramp to gamma0 over t_r = 1e-5 s (1 % of the shortest
// tau). The exact response of the linear model to that ramp, for t >= t_r:
//   sigma(t) = gamma0 [G_inf + G0 sum g_i (tau_i / t_r) exp(-t / tau_i) (exp(t_r / tau_i) - 1)]
// (the ramp is in the reference, not idealised as a step). Checked at every step to t = 0.5 s
// (five times the longest tau), relative to G0 gamma0 and to the stress itself.
constexpr double kRamp = 1e-5;
double ramp(double t) {
  return kGamma * std::min(1.0, t / kRamp);
}

TEST(Viscoelastic, StressRelaxationAfterARampFollowsTheProny) {
  const grip::Prony p = series();
  for (grip::Formulation form : kForms) {
    Driver d(form);
    double worst = 0, t_worst = 0;
    int n = 0;
    while (d.t < 0.5) {
      // 10 steps over the ramp, then dt = tau_1 / 20 growing to tau_3 / 20 (the update is exact
      // for a constant stress rate: the step only samples the curve)
      const double dt = d.t < kRamp - 1e-15 ? kRamp / 10 : std::max(5e-5, std::min(5e-3, d.t / 20));
      double s[6];
      d.step(dt, shear(ramp), s);
      if (d.t < kRamp * (1 + 1e-9)) continue;
      double G = 1.0 - p.g_sum();
      for (int i = 0; i < p.n; ++i)
        G += p.g[i] * p.tau[i] / kRamp * std::exp(-d.t / p.tau[i]) * std::expm1(kRamp / p.tau[i]);
      const double ref = kG0 * kGamma * G;
      const double err = std::abs(s[5] - ref) / ref;
      if (err > worst) worst = err, t_worst = d.t;
      ++n;
    }
    std::printf(
        "  %s: %d samples, worst |sigma_xz - G(t) gamma0| / (G(t) gamma0) = %.3g at t = %.4g s\n",
        name(form), n, worst, t_worst);
    EXPECT_LT(worst, 0.01) << name(form);
    grip::test::record(std::string("viscoelastic stress relaxation, ") + name(form),
                       "max relative error against G(t)", worst, 0.01)
        .note("3-term Prony, ramp 1e-5 s, t to 0.5 s");
  }
}

// (b) Harmonic shear gamma = gamma0 sin(omega t) at omega tau_2 = 0.1, 1, 10 (tau_2 = 1e-2 s).
// After 12 tau_3 + whole periods the start transient has decayed to exp(-12) = 6e-6; over the
// next period the Fourier projections of sigma give G' and G'', the loop area is
// pi G'' gamma0^2, and the dissipation the element reports over the period must equal the loop
// area (per unit volume: the cube has V = 1).
double g_omega = 0;
double harmonic(double t) {
  return kGamma * std::sin(g_omega * t);
}

TEST(Viscoelastic, HarmonicShearGivesTheStorageAndLossModuli) {
  const grip::Prony p = series();
  for (grip::Formulation form : kForms)
    for (double wt : {0.1, 1.0, 10.0}) {
      g_omega = wt / p.tau[1];
      const double T = 2 * kPi / g_omega;
      const int per = 1000;  // steps per period (the update is O(dt^2) off a sine: ~3e-6)
      const double dt = T / per;
      const int settle = static_cast<int>(std::ceil(12 * p.tau[2] / T));
      Driver d(form);
      const auto map = shear(harmonic);
      double s[6];
      for (int k = 0; k < settle * per; ++k) d.step(dt, map, s);
      double a = 0, b = 0, loop = 0, diss = 0, s_prev = s[5], g_prev = harmonic(d.t);
      for (int k = 0; k < per; ++k) {
        diss += d.step(dt, map, s);
        const double wt_mid = g_omega * (d.t - 0.5 * dt), sm = 0.5 * (s[5] + s_prev);
        a += sm * std::sin(wt_mid) * dt;
        b += sm * std::cos(wt_mid) * dt;
        loop += sm * (harmonic(d.t) - g_prev);
        s_prev = s[5], g_prev = harmonic(d.t);
      }
      const double G1 = 2 * a / (T * kGamma), G2 = 2 * b / (T * kGamma);
      double G1x = 1.0 - p.g_sum(), G2x = 0;
      for (int i = 0; i < p.n; ++i) {
        const double x = g_omega * p.tau[i];
        G1x += p.g[i] * x * x / (1 + x * x);
        G2x += p.g[i] * x / (1 + x * x);
      }
      G1x *= kG0, G2x *= kG0;
      const double e1 = std::abs(G1 / G1x - 1), e2 = std::abs(G2 / G2x - 1);
      const double loop_x = kPi * G2x * kGamma * kGamma;
      const double e3 = std::abs(loop / loop_x - 1), e4 = std::abs(diss / loop - 1);
      std::printf(
          "  %s omega tau = %g: G' %.6g (exact %.6g, %.2g), G'' %.6g (exact %.6g, %.2g); loop "
          "%.4g J/m^3 (pi G'' g0^2: %.2g), reported dissipation / loop - 1 = %.2g\n",
          name(form), wt, G1, G1x, e1, G2, G2x, e2, loop, e3, e4);
      EXPECT_LT(e1, 0.01) << name(form) << " " << wt;
      EXPECT_LT(e2, 0.01) << name(form) << " " << wt;
      EXPECT_LT(e3, 0.01) << name(form) << " " << wt;
      // the reported dissipation over a steady period is the loop area: the branches store
      // the same energy at both ends of the period
      EXPECT_LT(e4, 1e-3) << name(form) << " " << wt;
      const std::string c = std::string("viscoelastic harmonic shear, ") + name(form);
      grip::test::record(c, "G' relative error", e1, 0.01).level("omega tau", wt);
      grip::test::record(c, "G'' relative error", e2, 0.01).level("omega tau", wt);
      grip::test::record(c, "dissipation / loop area - 1", e4, 1e-3).level("omega tau", wt);
    }
}

// (c) Objectivity. The element is sheared (gamma 0.3, a finite strain) and held while it
// relaxes; the second run rotates it rigidly by 90 deg about y during the hold (x = R(t) A X,
// R from 0 to 90 deg over 2 ms). The referential branches see the same C: the Cauchy stress
// must be the rotated one, sigma' = R sigma R^T, and the dissipation of every step the same, to
// round-off (1e-9 relative).
double big(double t) {
  return 0.3 * std::min(1.0, t / 1e-3);
}

TEST(Viscoelastic, RigidRotationKeepsStressAndDissipation) {
  for (grip::Formulation form : kForms) {
    Driver a(form), b(form);
    auto rot = [](double t) { return 0.5 * kPi * std::clamp((t - 2e-3) / 2e-3, 0.0, 1.0); };
    auto plain = shear(big);
    auto turned = [&](double t, double* M) {
      double A[9];
      plain(t, A);
      const double c = std::cos(rot(t)), s = std::sin(rot(t));
      const double R[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
      grip::t3::mul(R, A, M);
    };
    double worst_d = 0, Dsum = 0;
    double sa[6], sb[6];
    for (int k = 0; k < 600; ++k) {
      const double da = a.step(1e-5, plain, sa), db = b.step(1e-5, turned, sb);
      Dsum += da;
      worst_d = std::max(worst_d, std::abs(da - db));
    }
    // after the rotation (t = 6 ms > 4 ms): R = 90 deg about y maps x -> -z, z -> x
    const double c = std::cos(rot(a.t)), s = std::sin(rot(a.t));
    const double R[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
    const double S[9] = {sa[0], sa[3], sa[5], sa[3], sa[1], sa[4], sa[5], sa[4], sa[2]};
    double RS[9], RSRt[9];
    grip::t3::mul(R, S, RS);
    grip::t3::mul_bt(RS, R, RSRt);
    const double want[6] = {RSRt[0], RSRt[4], RSRt[8], RSRt[1], RSRt[5], RSRt[2]};
    double err = 0, scale = 0;
    for (int k = 0; k < 6; ++k)
      err = std::max(err, std::abs(sb[k] - want[k])), scale = std::max(scale, std::abs(sa[k]));
    std::printf(
        "  %s: max |sigma_rotated - R sigma R^T| / max|sigma| = %.2g (max|sigma| %.4g Pa); "
        "max step dissipation difference %.2g J of %.4g J\n",
        name(form), err / scale, scale, worst_d, Dsum);
    EXPECT_GT(Dsum, 0.0);
    EXPECT_LT(err / scale, 1e-9) << name(form);
    EXPECT_LT(worst_d, 1e-9 * Dsum) << name(form);
    grip::test::record(std::string("viscoelastic objectivity, ") + name(form),
                       "stress after a 90 deg rotation, relative", err / scale, 1e-9);
  }
}

// An elastic block allocates no state; a viscoelastic one 1 (1-point) or 8 (full, fbar) points
// of 6 n + 18 doubles per element.
TEST(Viscoelastic, StateOnlyWhenThereAreTerms) {
  EXPECT_TRUE(cube(grip::Formulation::Full, grip::Prony{}).viscoelastic_state().empty());
  EXPECT_EQ(cube(grip::Formulation::Reduced, series()).viscoelastic_state().size(), 36u);
  EXPECT_EQ(cube(grip::Formulation::Fbar, series()).viscoelastic_state().size(), 8u * 36u);
  // the stress of a viscoelastic block needs the step
  const grip::ElementBlock b = cube(grip::Formulation::Reduced, series());
  std::vector<double> u(24), v(24), f(24);
  EXPECT_THROW(b.internal_forces(u.data(), v.data(), f.data(), false), std::logic_error);
}

}  // namespace

namespace {

constexpr double kFreq = 100.0;

// inputs/examples/viscoelastic_block.yaml (a block bonded at its base, its top driven in x at
// velocity v0 sin(2 pi 100 t), from rest), with a series of short times g = (0.2, 0.2, 0.1),
// tau = (0.1, 1, 3) ms, so that the start transient has decayed by exp(-13) at 40 ms; history
// rows at exact multiples of 50 us (200 per period).
grip::Json block_scene() {
  grip::Json s = grip::read_scene_file(std::string(GRIP_SOURCE_DIR) +
                                       "/inputs/examples/viscoelastic_block.yaml");
  s["material"]["viscoelastic"] = {{"g", {0.2, 0.2, 0.1}}, {"tau", {1e-4, 1e-3, 3e-3}}};
  s["output"]["exact_times"] = true;
  return s;
}

}  // namespace

// (d) The energy balance of a grip run with no damping of any kind: E = KE + IE + D - W stays
// at E(0) to 1e-5 of the largest internal energy (measured 1e-7: the overstress work is
// trapezoidal in the strain, the branches exact), and over the last, steady period the
// viscoelastic dissipation the run reports equals the area of the loop of the top's reaction
// against its displacement, sum (R_k + R_k-1)/2 (u_k - u_k-1) over the 200 rows, within 1 %
// (the trapezoidal sampling of the reaction, which carries the block's ringing, and the
// exp(-13) transient; measured below).
TEST(Viscoelastic, BlockRunClosesTheBalanceAndDissipatesTheLoop) {
  grip::RunOptions o;
  o.write_files = false;
  o.serial = true;
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(block_scene()), o);
  const int it = r.column("time"), iK = r.column("kinetic_energy"),
            iU = r.column("internal_energy"), iW = r.column("external_work"),
            iD = r.column("viscous_dissipation"), iV = r.column("viscoelastic_dissipation"),
            iR = r.column("reaction_shear_x");
  ASSERT_GE(iV, 0);
  double Umax = 0, err = 0;
  const auto& first = r.history.front();
  const double E0 = first[iK] + first[iU] + first[iD] - first[iW];
  for (const auto& h : r.history) {
    Umax = std::max(Umax, h[iU]);
    err = std::max(err, std::abs(h[iK] + h[iU] + h[iD] - h[iW] - E0));
    EXPECT_EQ(h[iD], h[iV]);  // no bulk viscosity, no damping: all of it is viscoelastic
  }
  const double w = 2 * kPi * kFreq, v0 = 0.06283185307179587;
  auto u = [&](double t) { return v0 * (1 - std::cos(w * t)) / w; };
  double loop = 0, D0 = 0, D1 = 0;
  for (size_t k = 1; k < r.history.size(); ++k) {
    const auto &a = r.history[k - 1], &b = r.history[k];
    if (a[it] < 0.04 - 1e-9) continue;
    if (D0 == 0) D0 = a[iV];
    loop += 0.5 * (a[iR] + b[iR]) * (u(b[it]) - u(a[it]));
    D1 = b[iV];
  }
  const double rel = std::abs((D1 - D0) / loop - 1);
  std::printf(
      "  %d steps; max |E - E0| %.3g J = %.3g of the largest internal energy %.4g J; run's "
      "max energy_error %.3g; last period: loop %.6g J, viscoelastic dissipation %.6g J "
      "(%.2g)\n",
      r.steps, err, err / Umax, Umax, r.max_energy_error, loop, D1 - D0, rel);
  EXPECT_GT(D1 - D0, 0.0);
  EXPECT_LT(err / Umax, 1e-5);
  EXPECT_LT(r.max_energy_error, 1e-4);
  EXPECT_LT(rel, 0.01);
  grip::test::record("viscoelastic block sheared at 100 Hz", "energy balance / max IE", err / Umax,
                     1e-5);
  grip::test::record("viscoelastic block sheared at 100 Hz", "dissipation per period / loop - 1",
                     rel, 0.01);
}

// The tread set of the example scene gives the loss factor of a tread compound over the
// excitation band of rolling: 0.1 <= tan delta <= 0.2 at 10, 100 and 1000 Hz (the closed form,
// which the harmonic test above verifies the model against).
TEST(Viscoelastic, TreadSeriesHasTheLossFactorOfATreadCompound) {
  const grip::Json s = grip::read_scene_file(std::string(GRIP_SOURCE_DIR) +
                                             "/inputs/examples/viscoelastic_block.yaml");
  const std::vector<double> g = s["material"]["viscoelastic"]["g"],
                            tau = s["material"]["viscoelastic"]["tau"];
  for (double f : {10.0, 100.0, 1000.0}) {
    double G1 = 1, G2 = 0;
    for (size_t i = 0; i < g.size(); ++i) {
      const double x = 2 * kPi * f * tau[i];
      G1 -= g[i] / (1 + x * x);
      G2 += g[i] * x / (1 + x * x);
    }
    std::printf("  %g Hz: tan delta %.3f\n", f, G2 / G1);
    EXPECT_GE(G2 / G1, 0.1) << f;
    EXPECT_LE(G2 / G1, 0.2) << f;
  }
}

// Bad series: an input error naming the key (exit 2 from the command line), in scene.material
// and in a named material of scene.materials.
TEST(Viscoelastic, BadSeriesNameTheKey) {
  auto message = [](grip::Json s) {
    try {
      grip::RunOptions o;
      o.write_files = false;
      o.serial = true;
      grip::check_scene(grip::resolve_scene(s), o);
    } catch (const grip::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  grip::Json s = block_scene();
  s["material"]["viscoelastic"] = {{"g", {0.6, 0.6}}, {"tau", {1.0, 1.0}}};
  EXPECT_EQ(message(s),
            "scene.material.viscoelastic.g: the relative moduli must sum to less than 1 (got 1.2)");
  s["material"]["viscoelastic"] = {{"g", {0.1, 0.2}}, {"tau", {1.0}}};
  EXPECT_EQ(message(s),
            "scene.material.viscoelastic.tau: 1 relaxation times for 2 relative moduli (one per "
            "term, equal lengths)");
  s["material"]["viscoelastic"] = {{"g", std::vector<double>(9, 0.01)},
                                   {"tau", std::vector<double>(9, 1.0)}};
  EXPECT_EQ(message(s), "scene.material.viscoelastic.g: at most 8 Prony terms (got 9)");
  s["material"] = {{"model", "linear_elastic"},
                   {"E", 1e6},
                   {"nu", 0.4},
                   {"viscoelastic", {{"g", {0.1}}, {"tau", {1.0}}}}};
  EXPECT_EQ(message(s),
            "scene.material.viscoelastic: needs a hyperelastic model (neo_hookean or "
            "mooney_rivlin), not linear_elastic");
  grip::Json m = block_scene();
  m["materials"]["tread"] = m["material"];
  m["materials"]["tread"]["viscoelastic"] = {{"g", {0.7, 0.3}}, {"tau", {1.0, 2.0}}};
  m.erase("material");
  m["parts"]["all"] = {{"elements", "all"}, {"material", "tread"}};
  m["parts"]["all"].update(m["element"]);
  m.erase("element");
  EXPECT_EQ(message(m),
            "scene.materials.tread.viscoelastic.g: the relative moduli must sum to less than 1 "
            "(got 1)");
}

// Requirement: the thermal module's pieces at exact values —
// heat partition, settings errors, the surface Laplacian's identities, the layer model and
// convection against their exact ODE solutions, energy closure, and klu = band = spgmr.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "tests/support/record.hpp"
#include "thermal/thermal.hpp"

namespace {

using grip::thermal::SurfaceHeat;
using grip::thermal::SurfaceTopology;
using grip::thermal::ThermalSettings;

// nx x ny nodes on a flat patch of spacing h (z = 0), node id i + nx j, quads counter-clockwise.
SurfaceTopology patch(int nx, int ny, double h) {
  SurfaceTopology s;
  s.n_local = s.n_owned = nx * ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.x.insert(s.x.end(), {i * h, j * h, 0.0});
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = i + nx * j;
      s.quads.insert(s.quads.end(), {a, a + 1, a + 1 + nx, a + nx});
    }
  return s;
}

// e = sqrt(k rho c) for rubber: sqrt(0.25 * 1100 * 1900) = sqrt(522500) = 722.8416...
// (722.842 to 6 digits; beta against granite, e = 2421, is 0.22992).
TEST(HeatPartition, EffusivityOfRubberAgainstGranite) {
  EXPECT_NEAR(grip::thermal::effusivity(0.25, 1100, 1900), 722.841614740048, 1e-9);
  const double beta = grip::thermal::partition_beta("effusivity", 0.5, 0.25, 1100, 1900, 2421);
  EXPECT_NEAR(beta, 722.841614740048 / (722.841614740048 + 2421), 1e-12);
  EXPECT_NEAR(beta, 0.229923, 5e-7);  // 6 digits of the exact value
  grip::test::record("heat partition, rubber on granite", "effusivity sqrt(k rho c)",
                     grip::thermal::effusivity(0.25, 1100, 1900), 1e-9)
      .reference(722.841614740048)
      .unit("W s^0.5/(m^2 K)");
  grip::test::record("heat partition, rubber on granite", "beta = e / (e + e_road)", beta, 5e-7)
      .reference(0.229923)
      .note("6 digits of the exact value");
  EXPECT_DOUBLE_EQ(grip::thermal::partition_beta("fixed", 0.3, 0.25, 1100, 1900, 2421), 0.3);
  // equal effusivities share the heat equally
  EXPECT_NEAR(grip::thermal::partition_beta("effusivity", 0, 1, 1, 1, 1), 0.5, 1e-15);
}

TEST(HeatPartition, ErrorMessages) {
  try {
    grip::thermal::partition_beta("half", 0.5, 0.25, 1100, 1900, 2421);
    FAIL();
  } catch (const grip::InputError& e) {
    EXPECT_STREQ(e.what(), "thermal.partition.type: expected fixed or effusivity (got half)");
  }
  try {
    grip::thermal::partition_beta("fixed", 1.5, 0.25, 1100, 1900, 2421);
    FAIL();
  } catch (const grip::InputError& e) {
    EXPECT_STREQ(e.what(), "thermal.partition.beta: expected a value in [0, 1] (got 1.500000)");
  }
}

TEST(SurfaceHeat, SettingsErrorMessages) {
  const SurfaceTopology s = patch(2, 2, 1e-3);
  auto message = [&](ThermalSettings t) {
    try {
      SurfaceHeat heat(t, s);
    } catch (const grip::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ThermalSettings t;
  t.model = "slab";
  EXPECT_EQ(message(t), "thermal.model: expected columns or layer (got slab)");
  t = ThermalSettings();
  t.grading = 0.5;
  EXPECT_EQ(message(t), "thermal.columns.grading: expected >= 1 (got 0.5)");
  t = ThermalSettings();
  t.cells = 0;
  EXPECT_EQ(message(t), "thermal.columns.cells: expected >= 1 (got 0)");
  t = ThermalSettings();
  t.linear_solver = "lapack";
  EXPECT_EQ(message(t),
            "thermal.cvode.linear_solver: expected klu, band, spgmr or columns (got lapack)");
  SurfaceTopology empty;  // no node on the only rank
  try {
    SurfaceHeat heat(ThermalSettings(), empty, MPI_COMM_SELF);
    FAIL();
  } catch (const grip::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "thermal: the surface needs 0 <= n_owned <= n_local nodes (1 on one rank)");
  }
  SurfaceTopology bad = s;
  bad.n_local = 5;  // a ghost node but no ghost update
  bad.x.insert(bad.x.end(), {0, 0, 1});
  try {
    SurfaceHeat heat(ThermalSettings(), bad);
    FAIL();
  } catch (const grip::InputError& e) {
    EXPECT_STREQ(e.what(), "thermal: a surface with ghost nodes needs a ghost update");
  }
}

TEST(SurfaceLaplacian, AreasRowSumsSymmetryAndLinearFields) {
  // A 5 x 4 patch of 1 mm x 2 mm quads, tilted and curved out of plane a little: the areas sum
  // to the surface area, K = A L is symmetric with zero row sums, and K x = 0 at interior nodes
  // for a field linear in the surface coordinates (identities: 1e-12 relative).
  const int nx = 5, ny = 4;
  SurfaceTopology s = patch(nx, ny, 1.0);
  for (int n = 0; n < s.n_local; ++n) {
    const double u = s.x[3 * n] * 1e-3, v = s.x[3 * n + 1] * 2e-3;  // surface coordinates
    // rotate the plane by 30 degrees about the x axis
    s.x[3 * n] = u;
    s.x[3 * n + 1] = v * std::cos(M_PI / 6);
    s.x[3 * n + 2] = v * std::sin(M_PI / 6);
  }
  const auto L = grip::thermal::build_surface_laplacian(s.n_local, s.n_owned, s.x, s.quads);
  const double total = std::accumulate(L.area.begin(), L.area.end(), 0.0);
  EXPECT_NEAR(total, 4e-3 * 6e-3, 1e-12 * 24e-6);
  auto K = [&](int n, int m) {
    for (int p = L.row_ptr[n]; p < L.row_ptr[n + 1]; ++p)
      if (L.col[p] == m) return L.area[n] * L.value[p];
    return 0.0;
  };
  const double scale = K(6, 6);
  for (int n = 0; n < s.n_owned; ++n) {
    double row = 0;
    for (int p = L.row_ptr[n]; p < L.row_ptr[n + 1]; ++p) row += L.value[p];
    EXPECT_NEAR(row * L.area[n], 0.0, 1e-12 * scale);
    for (int m = 0; m < s.n_owned; ++m) EXPECT_NEAR(K(n, m), K(m, n), 1e-12 * scale);
  }
  for (int j = 1; j + 1 < ny; ++j)
    for (int i = 1; i + 1 < nx; ++i) {
      const int n = i + nx * j;
      double Ku = 0, Kv = 0;  // u = i mm, v = 2 j mm
      for (int p = L.row_ptr[n]; p < L.row_ptr[n + 1]; ++p) {
        const int m = L.col[p];
        Ku += L.area[n] * L.value[p] * (m % nx) * 1e-3;
        Kv += L.area[n] * L.value[p] * (m / nx) * 2e-3;
      }
      EXPECT_NEAR(Ku, 0.0, 1e-12 * scale * 1e-3);
      EXPECT_NEAR(Kv, 0.0, 1e-12 * scale * 1e-3);
    }
  // 1-D check of the values on the flat unit-square mesh: interior K_nn = 8/3, edge
  // neighbours -1/3, diagonal neighbours -1/3 (bilinear quad stiffness [Hughes 3.5])
  const SurfaceTopology flat = patch(3, 3, 1.0);
  const auto F = grip::thermal::build_surface_laplacian(9, 9, flat.x, flat.quads);
  EXPECT_NEAR(F.area[4], 1.0, 1e-14);
  for (int p = F.row_ptr[4]; p < F.row_ptr[5]; ++p)
    EXPECT_NEAR(F.value[p], F.col[p] == 4 ? 8.0 / 3 : -1.0 / 3, 1e-14);
}

TEST(SurfaceLaplacian, ReverseCuthillMcKeeRestoresTheGridBandwidth) {
  // A 12 x 7 grid with its nodes shuffled: natural order has node bandwidth nx + 1 = 13;
  const int nx = 12, ny = 7, N = nx * ny;
  SurfaceTopology s = patch(nx, ny, 1e-3);
  std::vector<int> shuffle(N);
  std::iota(shuffle.begin(), shuffle.end(), 0);
  std::mt19937 rng(42);
  std::shuffle(shuffle.begin(), shuffle.end(), rng);
  SurfaceTopology t = s;
  for (int n = 0; n < N; ++n)
    for (int d = 0; d < 3; ++d) t.x[3 * shuffle[n] + d] = s.x[3 * n + d];
  for (int& q : t.quads) q = shuffle[q];
  const auto L = grip::thermal::build_surface_laplacian(N, N, t.x, t.quads);
  std::vector<int> identity(N);
  std::iota(identity.begin(), identity.end(), 0);
  const int b_shuffled = grip::thermal::node_bandwidth(L, identity);
  const int b_rcm = grip::thermal::node_bandwidth(L, grip::thermal::reverse_cuthill_mckee(L));
  std::printf("node bandwidth: shuffled %d, RCM %d (natural order %d)\n", b_shuffled, b_rcm,
              nx + 1);
  // A level-structure order has bandwidth <= 2 w - 1, w its widest level: from a corner the
  // levels of the 9-point grid graph are {max(i, j) = k}, at most 2 ny - 1 = 13 nodes -> 25.
  EXPECT_GT(b_shuffled, 30);
  EXPECT_LE(b_rcm, 2 * (2 * ny - 1) - 1);
}

ThermalSettings layer_settings() {
  ThermalSettings t;
  t.model = "layer";
  t.layer_thickness = 1e-4;
  t.bulk_conductance = 2500;
  t.rtol = 1e-9;
  t.atol = 1e-9;
  return t;
}

TEST(SurfaceHeat, LayerModelAgainstItsExactSolution) {
  // Uniform flux on a patch (lateral conduction inactive): every node is the ODE
  // rho c h dT/dt = q - H (T - T0), T = T0 + q/H (1 - exp(-H t / (rho c h))).
  // Tolerance: CVODE's global error at rtol = 1e-9 on T ~ 300 K stays below 1e3 rtol T =
  // 3e-4 K... in practice ~1e-7 K; we assert 1e-5 K, 1e-6 of the 20 K rise.
  for (const char* solver : {"klu", "band", "spgmr"}) {
    ThermalSettings t = layer_settings();
    t.linear_solver = solver;
    SurfaceHeat heat(t, patch(3, 3, 1e-3));
    const double q = 5e4, H = t.bulk_conductance, tau = t.rho * t.c * t.layer_thickness / H;
    std::vector<double> qn(heat.num_owned(), q);
    std::vector<unsigned char> contact(heat.num_owned(), 1);
    heat.set_forcing(qn.data(), contact.data());
    double worst = 0;
    for (double time : {0.1 * tau, tau, 3 * tau}) {
      heat.advance_to(time);
      const double exact = t.T0 + q / H * (1 - std::exp(-time / tau));
      for (int n = 0; n < heat.num_owned(); ++n) {
        EXPECT_NEAR(heat.surface_temperature()[n], exact, 1e-5) << solver << " t " << time;
        worst = std::max(worst, std::abs(heat.surface_temperature()[n] - exact));
      }
    }
    std::printf("layer, %s: max error %.2e K\n", solver, worst);
    grip::test::record(std::string("layer model, constant flux, ") + solver,
                       "max error vs T0 + q/H (1 - exp(-t/tau))", worst, 1e-5)
        .unit("K")
        .note("rise 20 K; CVODE rtol 1e-9");
    // energy: input = stored + bulk loss (J/m^2 per node), closure to 1e-6 of the input
    const double in = heat.heat_input(4), st = heat.stored_heat(4), bulk = heat.bulk_loss(4);
    EXPECT_NEAR(in, q * 3 * tau, 1e-12 * in);
    EXPECT_NEAR(in - st - bulk, 0.0, 1e-6 * in) << solver;
    grip::test::record(std::string("layer model, constant flux, ") + solver,
                       "energy closure (input - stored - bulk) / input", (in - st - bulk) / in,
                       1e-6);
  }
}

TEST(SurfaceHeat, ConvectionAgainstExponentialDecay) {
  // Layer without bulk conductance, no node in contact, no flux, initial T1: T = T_air +
  // (T1 - T_air) exp(-h_c t / (rho c h)); columns with one cell give the same ODE apart from
  // the surface reconstruction, so only the layer is checked. Tolerance 1e-5 K of 50 K as above.
  ThermalSettings t = layer_settings();
  t.bulk_conductance = 0;
  t.h_conv = 200;
  t.T_air = 280;
  SurfaceHeat heat(t, patch(2, 2, 1e-3));
  std::vector<double> T1(heat.num_owned(), 330.0), q(heat.num_owned(), 0.0);
  heat.set_temperature(T1.data());
  heat.set_forcing(q.data(), nullptr);  // nullptr: no node in contact
  const double tau = t.rho * t.c * t.layer_thickness / t.h_conv;
  for (double time : {0.5 * tau, 2 * tau}) {
    heat.advance_to(time);
    const double exact = 280 + 50 * std::exp(-time / tau);
    EXPECT_NEAR(heat.surface_temperature()[0], exact, 1e-5);
    std::printf("convection t = %.1f tau: error %.2e K\n", time / tau,
                heat.surface_temperature()[0] - exact);
    grip::test::record("layer model, convection decay",
                       "error at t = " + std::to_string(time / tau).substr(0, 3) + " tau",
                       heat.surface_temperature()[0] - exact, 1e-5)
        .unit("K")
        .note("exact T_air + (T1 - T_air) exp(-h_c t/(rho c h)), 50 K drop");
  }
  // the convection loss is the drop of stored heat (closure to 1e-6 of the loss)
  const auto e = heat.energy();
  EXPECT_NEAR(e.stored_initial - e.stored, e.convection, 1e-6 * e.convection);
  EXPECT_NEAR(e.residual(), 0.0, 1e-6 * e.convection);
  grip::test::record("layer model, convection decay", "energy residual / convection loss",
                     e.residual() / e.convection, 1e-6);
}

TEST(SurfaceHeat, RoadConductanceAgainstExponentialDecay) {
  // The same ODE at nodes in contact, with the road instead of the air: T = T_road + (T1 -
  // T_road) exp(-h_road t / (rho c h)); the air's coefficient must not act there. 1e-5 K of 50 K.
  ThermalSettings t = layer_settings();
  t.bulk_conductance = 0;
  t.h_conv = 1e4;  // would decay 50 x faster if it were used
  t.T_air = 250;
  t.h_road = 200;
  t.T_road = 280;
  SurfaceHeat heat(t, patch(2, 2, 1e-3));
  std::vector<double> T1(heat.num_owned(), 330.0), q(heat.num_owned(), 0.0);
  std::vector<unsigned char> contact(heat.num_owned(), 1);
  heat.set_temperature(T1.data());
  heat.set_forcing(q.data(), contact.data());
  const double tau = t.rho * t.c * t.layer_thickness / t.h_road;
  for (double time : {0.5 * tau, 2 * tau}) {
    heat.advance_to(time);
    const double exact = 280 + 50 * std::exp(-time / tau);
    EXPECT_NEAR(heat.surface_temperature()[0], exact, 1e-5);
    grip::test::record("layer model, road conductance decay",
                       "error at t = " + std::to_string(time / tau).substr(0, 3) + " tau",
                       heat.surface_temperature()[0] - exact, 1e-5)
        .unit("K")
        .note("the air's h_c = 1e4 must not act at contact nodes");
  }
  const auto e = heat.energy();
  EXPECT_NEAR(e.residual(), 0.0, 1e-6 * e.convection);
  grip::test::record("layer model, road conductance decay", "energy residual / loss",
                     e.residual() / e.convection, 1e-6);
}

// A non-uniform case that exercises every term: graded columns, a flux spot, half the nodes
// out of contact with convection, lateral conduction.
ThermalSettings mixed_settings(const char* solver) {
  ThermalSettings t;
  t.cells = 8;
  t.depth = 1e-3;
  t.grading = 1.5;
  t.h_conv = 500;
  t.T_air = 283;
  t.rtol = 1e-8;
  t.atol = 1e-8;
  t.linear_solver = solver;
  return t;
}

void mixed_forcing(SurfaceHeat& heat, int nx, int phase) {
  std::vector<double> q(heat.num_owned());
  std::vector<unsigned char> contact(heat.num_owned());
  for (int n = 0; n < heat.num_owned(); ++n) {
    const int i = n % nx, j = n / nx;
    contact[n] = (i + phase) % nx < nx / 2;
    q[n] = contact[n] ? 2e5 * (1 + 0.5 * std::sin(0.7 * i + 0.3 * j)) : 0.0;
  }
  heat.set_forcing(q.data(), contact.data());
}

TEST(SurfaceHeat, SolversAgreeAndEnergyCloses) {
  // klu, band and spgmr solve the same ODE: their answers differ by at most the sum of their
  // global time-integration errors. At rtol = 1e-8 on T ~ 300 K that is below 1e-4 K (a
  // generous 30 rtol T per run, over 10 syncs); the rise is ~10 K.
  const int nx = 6, ny = 4;  // small: the band LU costs N ml (ml + mu), ml = 7 nodes x 9
  std::vector<std::vector<double>> Ts;
  for (const char* solver : {"klu", "band", "spgmr", "columns"}) {
    SurfaceHeat heat(mixed_settings(solver), patch(nx, ny, 0.5e-3));
    for (int k = 1; k <= 10; ++k) {  // the forcing moves every 1 ms (a rolling contact)
      mixed_forcing(heat, nx, k);
      heat.advance_to(1e-3 * k);
    }
    Ts.emplace_back(heat.surface_temperature(), heat.surface_temperature() + heat.num_owned());
    const auto st = heat.stats();
    std::printf(
        "%-5s steps %ld rhs %ld jac %ld lin_iters %ld prec %ld err_fails %ld "
        "nl_iters %ld h_last %.3g est_err %.2g bandwidth %d\n",
        solver, st.steps, st.rhs_evals, st.jac_evals, st.lin_iters, st.prec_evals,
        st.err_test_fails, st.nonlin_iters, st.last_step, st.est_local_error, heat.bandwidth());
    EXPECT_EQ(grip::thermal::to_string(st.solver), std::string(solver));
    EXPECT_GT(st.steps, 0);
    EXPECT_LE(st.est_local_error, 1.0 + 1e-12);  // CVODE accepts a step only with norm <= 1
    // Energy closure (area weighted): the BDF formula preserves the linear invariant
    // E + losses - input exactly up to the Newton/linear-solve residual, which CVODE keeps
    // below 0.1 of the local error test: 1e-6 of the input is ~100 rtol.
    const auto e = heat.energy();
    std::printf("      energy: input %.6e stored %.6e convection %.6e residual %.2e\n", e.input,
                e.stored, e.convection, e.residual());
    EXPECT_GT(e.convection, 0.0);
    EXPECT_NEAR(e.residual(), 0.0, 1e-6 * e.input) << solver;
    grip::test::record("graded columns, moving flux, convection, lateral (10 syncs)",
                       std::string("energy residual / input, ") + solver, e.residual() / e.input,
                       1e-6);
    grip::test::record("graded columns, moving flux, convection, lateral (10 syncs)",
                       std::string("CVODE steps, ") + solver, double(st.steps), NAN)
        .info()
        .note(std::to_string(st.rhs_evals) + " RHS evaluations");
    double Tmax = 0;
    for (double T : Ts.back()) Tmax = std::max(Tmax, T - 293.15);
    EXPECT_GT(Tmax, 1.0);  // the test heats the surface noticeably
  }
  double d_band = 0, d_spgmr = 0, d_cols = 0;
  for (std::size_t n = 0; n < Ts[0].size(); ++n) {
    EXPECT_NEAR(Ts[1][n], Ts[0][n], 1e-4) << "band vs klu, node " << n;
    EXPECT_NEAR(Ts[2][n], Ts[0][n], 1e-4) << "spgmr vs klu, node " << n;
    EXPECT_NEAR(Ts[3][n], Ts[0][n], 1e-4) << "columns vs klu, node " << n;
    d_band = std::max(d_band, std::abs(Ts[1][n] - Ts[0][n]));
    d_spgmr = std::max(d_spgmr, std::abs(Ts[2][n] - Ts[0][n]));
    d_cols = std::max(d_cols, std::abs(Ts[3][n] - Ts[0][n]));
  }
  std::printf(
      "max |band - klu| = %.2e K, max |spgmr - klu| = %.2e K, max |columns - klu| = %.2e K\n",
      d_band, d_spgmr, d_cols);
  grip::test::record("graded columns, moving flux, convection, lateral (10 syncs)",
                     "max |band - klu|", d_band, 1e-4)
      .unit("K")
      .note("sum of the global time errors at rtol 1e-8");
  grip::test::record("graded columns, moving flux, convection, lateral (10 syncs)",
                     "max |spgmr - klu|", d_spgmr, 1e-4)
      .unit("K");
  grip::test::record("graded columns, moving flux, convection, lateral (10 syncs)",
                     "max |columns - klu|", d_cols, 1e-4)
      .unit("K")
      .note("columns: Newton with the column blocks only");
}

TEST(SurfaceHeat, JacobianAndPreconditionerAreExact) {
  // The model is linear in the unknowns, so for any y and v (tolerances: round-off of sums of
  // ~30 terms of size |J| |v|, 1e-12 relative to that scale):
  //   rhs(y + v) - rhs(y) = J v (jacobian_times)  = CSR values applied to v  (klu pattern),
  // and the preconditioner solve inverts I - gamma J_nn exactly, J_nn = the node's own column
  // block of the CSR Jacobian.
  for (const char* model : {"columns", "layer"}) {
    ThermalSettings t = mixed_settings("klu");
    t.model = model;
    t.bulk_conductance = 3000;
    t.lateral_jacobian = true;  // the exact Jacobian (the default leaves out lateral couplings)
    const int nx = 5, ny = 4;
    SurfaceHeat heat(t, patch(nx, ny, 0.5e-3));
    mixed_forcing(heat, nx, 1);  // half the nodes with convection, the others with flux
    const int64_t N = heat.num_unknowns();
    const int nc = static_cast<int>(N / heat.num_owned());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<double> y(N), v(N), y_v(N), f0(N), f1(N), Jv(N), Jcsr(N, 0.0);
    for (int64_t i = 0; i < N; ++i) y[i] = 300 + 10 * U(rng), v[i] = U(rng), y_v[i] = y[i] + v[i];
    heat.rhs(0, y.data(), f0.data());
    heat.rhs(0, y_v.data(), f1.data());
    heat.jacobian_times(v.data(), Jv.data());
    const grip::thermal::CsrPattern& P = heat.jacobian_pattern();
    std::vector<double> J(P.row_ptr.back());
    heat.jacobian_values(0, y.data(), J.data());
    double scale = 0;
    for (double a : J) scale = std::max(scale, std::abs(a));
    for (int64_t i = 0; i < N; ++i)
      for (int64_t p = P.row_ptr[i]; p < P.row_ptr[i + 1]; ++p) Jcsr[i] += J[p] * v[P.col[p]];
    for (int64_t i = 0; i < N; ++i) {
      EXPECT_NEAR(f1[i] - f0[i], Jv[i], 1e-12 * scale * 300) << model << " row " << i;
      EXPECT_NEAR(Jcsr[i], Jv[i], 1e-12 * scale) << model << " row " << i;
    }
    // preconditioner: r = (I - gamma J_nn) x, then psolve(r) must give x back
    const double gamma = 1e-4;
    std::vector<double> x(N), r(N), z(N);
    for (int64_t i = 0; i < N; ++i) x[i] = U(rng);
    for (int64_t i = 0; i < N; ++i) {
      r[i] = x[i];
      for (int64_t p = P.row_ptr[i]; p < P.row_ptr[i + 1]; ++p)
        if (P.col[p] / nc == i / nc) r[i] -= gamma * J[p] * x[P.col[p]];  // same node
    }
    heat.preconditioner_setup(gamma);
    heat.preconditioner_solve(r.data(), z.data());
    for (int64_t i = 0; i < N; ++i) EXPECT_NEAR(z[i], x[i], 1e-12 * gamma * scale) << model;
  }
}

}  // namespace

// Requirement: with PCAM a block slides as steadily as with the nodal area, with physical
// pressures. inputs/regression/pcam_steady_slide.yaml (120 N, 2 m/s, mu0 = 0.8, k = 0.1,
// WLF-Savkoor, heating) over t = 10-30 ms:
//   - pcam: normal force within 3 % of 120 N, mu_eff spread under 0.02, largest pressure
//     under 5 MPa (the loaded edge carries 2.2 MPa; the binary count of nodes in contact
//     reached 1e10-1e12 Pa on this scene);
//   - nodal: normal force within 3 % of 120 N, largest pressure under the pcam one (the side
//     faces add area to the edge nodes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

struct Steady {
  Range N, mu, p;
};

Steady run(const std::string& area) {
  grip::Json scene = grip::read_scene_file(std::string(GRIP_SOURCE_DIR) +
                                           "/inputs/regression/pcam_steady_slide.yaml");
  scene["contact"]["area"] = area;
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(scene), o);
  Steady s;
  const int ct = r.column("time"), cN = r.column("normal_force"), cm = r.column("mu_eff"),
            cp = r.column("max_contact_pressure");
  for (const auto& row : r.history) {
    if (row[ct] < 0.01) continue;
    s.N.add(row[cN]);
    s.mu.add(row[cm]);
    s.p.add(row[cp]);
  }
  std::printf("%s: normal force %.3f-%.3f N, mu_eff %.4f-%.4f, largest pressure %.3g Pa, %.1f s\n",
              area.c_str(), s.N.lo, s.N.hi, s.mu.lo, s.mu.hi, s.p.hi, r.wall_time_s);
  return s;
}

}  // namespace

TEST(PcamSteadySlide, SlidesSteadilyWithPhysicalPressures) {
  const Steady pcam = run("pcam"), nodal = run("nodal");
  for (const Steady* s : {&pcam, &nodal}) {
    EXPECT_GT(s->N.lo, 0.97 * 120.0);
    EXPECT_LT(s->N.hi, 1.03 * 120.0);
  }
  EXPECT_LT(pcam.mu.hi - pcam.mu.lo, 0.02);
  EXPECT_GT(pcam.mu.lo, 0.5);  // sliding, not stuck
  EXPECT_LT(pcam.p.hi, 5e6);
  EXPECT_LT(nodal.p.hi, pcam.p.hi);
  const char* c = "PCAM steady slide, 8 x 8 x 4 block, 120 N, 2 m/s, heated";
  grip::test::record(c, "pcam: largest |normal force / 120 N - 1|",
                     std::max(pcam.N.hi / 120 - 1, 1 - pcam.N.lo / 120), 0.03);
  grip::test::record(c, "pcam: mu_eff spread (t = 10-30 ms)", pcam.mu.hi - pcam.mu.lo, 0.02);
  grip::test::record(c, "pcam: largest contact pressure, Pa", pcam.p.hi, 5e6);
  grip::test::record(c, "nodal: largest |normal force / 120 N - 1|",
                     std::max(nodal.N.hi / 120 - 1, 1 - nodal.N.lo / 120), 0.03);
}

// Requirement: the PCAM weight and area against hand values: w(phi) at alpha = 20 (with the
// nodes out of contact beyond the share's transition, the PCAM paper's binary count), the
// projected area of a tilted face, side faces of a pressed block counted by `nodal` and not by
// `pcam`, and the continuity of the area in the gaps (the contact share of contact.pcam_gap).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "contact/contact_pair.hpp"
#include "tests/support/record.hpp"

namespace {

// One face (or a few) pressed into a plane z = 0 by moving chosen nodes below it.
struct Faces {
  std::vector<double> x0, u, v, mass, f;
  std::vector<std::array<int, 4>> faces;
};

grip::ContactPair make_pair(const Faces& s, bool pcam, double alpha = 20.0, double floor = 0.0,
                            double pcam_gap = 1e-4, bool penetrated_floor = false) {
  grip::RigidSurface road;  // plane z = 0, normal +z
  grip::ContactParams p;
  p.pcam = pcam;
  p.pcam_gap = pcam_gap;  // default here: 1e-4 of the unit face, the PCAM paper's binary count
  p.area_floor = floor;
  p.pcam_alpha = alpha;
  p.pcam_penetrated_floor = penetrated_floor;
  const int n = static_cast<int>(s.x0.size() / 3);
  auto identity = [](double*, int) {};
  return grip::ContactPair(s.faces, std::vector<double>(s.faces.size(), 1e6), s.x0.data(),
                           s.mass.data(), n, n, road, p, identity);
}

TEST(Pcam, WeightAtAlpha20) {
  // w = exp(20 (phi - 1)) for 1..4 of 4 nodes: 3.059e-7, 4.540e-5, 6.738e-3, 1 (hand values)
  const double expect[4] = {3.059e-7, 4.540e-5, 6.738e-3, 1.0};
  for (int nc = 1; nc <= 4; ++nc) {
    // unit square face at z = +1e-3 with nc nodes pushed to z = -1e-6
    Faces s;
    s.x0 = {0, 0, 1e-3, 1, 0, 1e-3, 1, 1, 1e-3, 0, 1, 1e-3};
    s.u.assign(12, 0.0);
    for (int a = 0; a < nc; ++a) s.u[3 * a + 2] = -1e-3 - 1e-6;
    s.v.assign(12, 0.0);
    s.mass.assign(4, 1.0);
    s.f.assign(12, 0.0);
    s.faces = {{0, 1, 2, 3}};
    auto pair = make_pair(s, true);
    pair.apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
               [](double*, int) {});
    // the face is (nearly) flat: |a . n| = 1 (up to the tilt of 1e-3), each node gets w/4
    const double w = std::exp(20.0 * (0.25 * nc - 1.0));
    EXPECT_NEAR(w, expect[nc - 1], 5e-4 * expect[nc - 1]);  // the hand values' 4 digits
    char w_text[32];
    std::snprintf(w_text, sizeof w_text, "%.4g", expect[nc - 1]);
    double dev = 0;
    for (int a = 0; a < nc; ++a) dev = std::max(dev, std::abs(pair.area_pcam()[a] - w / 4) / w);
    grip::test::record(
        "PCAM weight, alpha = 20",
        "node area / (w/4) - 1 with " + std::to_string(nc) + " of 4 nodes in contact", dev, 2e-6)
        .note(std::string("w = exp(20 (phi - 1)) = ") + w_text +
              " (hand value); the nodes are 1e-3 off the plane");
    // (the nodes are 1e-3 off the plane: |a . n| = 1 - O(1e-6))
    for (int a = 0; a < nc; ++a) EXPECT_NEAR(pair.area_pcam()[a], w / 4, 2e-6 * w) << nc;
    // with the default floor A_min = 1e-6 A_nodal the area is max(w/4, 2.5e-7)
    auto floored = make_pair(s, true, 20.0, grip::ContactParams().area_floor, 1e-4);
    floored.apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
                  [](double*, int) {});
    EXPECT_NEAR(floored.area_pcam()[0], std::max(w / 4, 1e-6 * floored.area_nodal()[0]), 2e-6 * w);
  }
}

TEST(Pcam, ProjectedAreaOfATiltedFace) {
  // a unit square tilted by 60 degrees about x: |a . e_z| = cos 60 = 0.5; all nodes in contact
  const double c = 0.5, s60 = std::sqrt(3.0) / 2;
  Faces s;
  s.x0 = {0, 0, -1e-3, 1, 0, -1e-3, 1, c, s60 - 1e-3, 0, c, s60 - 1e-3};
  s.u.assign(12, 0.0);
  s.v.assign(12, 0.0);
  s.mass.assign(4, 1.0);
  s.f.assign(12, 0.0);
  s.faces = {{0, 1, 2, 3}};
  grip::RigidSurface road;
  road.point[2] = 1.0;  // every node below z = 1: all in contact
  grip::ContactParams p;
  auto pair = grip::ContactPair(s.faces, {1e6}, s.x0.data(), s.mass.data(), 4, 4, road, p,
                                [](double*, int) {});
  pair.apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
             [](double*, int) {});
  double A = 0, An = 0;
  for (int a = 0; a < 4; ++a) A += pair.area_pcam()[a], An += pair.area_nodal()[a];
  EXPECT_NEAR(A, 0.5, 1e-14);   // projected: cos 60
  EXPECT_NEAR(An, 1.0, 1e-14);  // nodal: the full area
  grip::test::record("PCAM, unit face tilted by 60 degrees", "pcam area - cos 60", A - 0.5, 1e-14);
  grip::test::record("PCAM, unit face tilted by 60 degrees", "nodal area - 1", An - 1.0, 1e-14);
}

TEST(Pcam, SideFacesCountedByNodalNotByPcam) {
  // an L of two faces sharing the edge nodes 0, 1 at z = 0: a bottom face (z = 0) and a side
  // face (x-z plane, going up to z = 1). The bottom nodes penetrate; the side's top nodes don't.
  Faces s;
  s.x0 = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,  // bottom face nodes 0..3
          1, 0, 1, 0, 0, 1};                   // side face top nodes 4, 5
  s.u.assign(18, 0.0);
  for (int a = 0; a < 4; ++a) s.u[3 * a + 2] = -1e-6;
  s.v.assign(18, 0.0);
  s.mass.assign(6, 1.0);
  s.f.assign(18, 0.0);
  s.faces = {{0, 3, 2, 1}, {0, 1, 4, 5}};
  for (bool pcam : {true, false}) {
    grip::RigidSurface road;
    grip::ContactParams p;
    p.pcam = pcam;
    auto pair = grip::ContactPair(s.faces, {1e6, 1e6}, s.x0.data(), s.mass.data(), 6, 6, road, p,
                                  [](double*, int) {});
    pair.apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
               [](double*, int) {});
    // node 0: bottom share 1/4 in both; the side share 1/4 only in nodal (pcam: the side face
    // is vertical, |a . n| = 0, and has phi = 1/2)
    // the side face is 1 + 1e-6 high once its bottom edge has moved down by 1e-6
    EXPECT_NEAR(pair.area_nodal()[0], 0.25 + 0.25 * (1 + 1e-6), 1e-12);
    if (pcam) EXPECT_NEAR(pair.area_pcam()[0], 0.25, 1e-12);
    grip::test::record(
        "PCAM, side face of a pressed corner",
        std::string(pcam ? "pcam" : "nodal") + " area of the edge node - expected",
        pcam ? pair.area_pcam()[0] - 0.25 : pair.area_nodal()[0] - (0.25 + 0.25 * (1 + 1e-6)),
        1e-12)
        .note(pcam ? "side face not counted" : "side face counted");
  }
}

// A node a few nanometres off the road must not change its neighbour's area 400-fold (the
// binary count did: 3 of 4 nodes in contact gives w = 6.7e-3). Two unit faces side by side on
// the road; node 5 (a corner of the right face, shared with nothing) is lifted from -1 nm to
// 2 g_c. The area of node 1 (on both faces, in contact) must be continuous: between two lifts
// dg apart it changes by at most |dA/dg| dg with |dA/dg| <= A_f/4 alpha/4 max|dc/dg| =
// 1/4 x 20/4 x 1.5/g_c (the cubic share 1 - 3r^2 + 2r^3 has slope 1.5/g_c at most).
TEST(Pcam, AreaIsContinuousInTheGaps) {
  const double g_c = 0.25;  // pcam_gap x face length 1
  auto area_of_node1 = [&](double lift) {
    Faces s;
    // nodes 0 1 2 / 3 4 5 on y = 0 and y = 1; faces [0 1 4 3] and [1 2 5 4]
    s.x0 = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
    s.u.assign(18, 0.0);
    for (int a = 0; a < 6; ++a) s.u[3 * a + 2] = -1e-9;
    s.u[3 * 5 + 2] = lift;
    s.v.assign(18, 0.0);
    s.mass.assign(6, 1.0);
    s.f.assign(18, 0.0);
    s.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    auto pair = make_pair(s, true, 20.0, 0.0, g_c);
    pair.apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
               [](double*, int) {});
    return pair.area_pcam()[1];
  };
  // both faces in contact: 1/4 + 1/4
  EXPECT_NEAR(area_of_node1(-1e-9), 0.5, 1e-12);
  // 10 nm up: the area is still that of full contact to 1e-6 (it was 0.25 (1 + 6.7e-3) before)
  const double a10nm = area_of_node1(1e-8);
  EXPECT_NEAR(a10nm, 0.5, 1e-6);
  grip::test::record("PCAM area continuity", "area change of a neighbour when a node lifts 10 nm",
                     std::abs(a10nm - 0.5) / 0.5, 1e-6)
      .note("unit faces, pcam_gap 0.25; the binary count changed it by 49.7 %");
  // beyond g_c the node is out: the right face has phi = 3/4, w = exp(-5)
  EXPECT_NEAR(area_of_node1(2 * g_c), 0.25 + 0.25 * std::exp(-5.0), 1e-9);
  // Lipschitz bound over a sweep through the transition
  const double bound = 0.25 * 20.0 / 4.0 * 1.5 / g_c;
  double worst = 0, prev = area_of_node1(-1e-9), g_prev = -1e-9;
  for (int k = 1; k <= 2000; ++k) {
    const double g = -1e-9 + k * (2 * g_c) / 2000;
    const double a = area_of_node1(g);
    worst = std::max(worst, std::abs(a - prev) / (g - g_prev));
    prev = a;
    g_prev = g;
  }
  EXPECT_LE(worst, bound * (1 + 1e-3));
  grip::test::record("PCAM area continuity", "largest |dA/dg| / bound over the transition",
                     worst / bound, 1.0);
}

// The share keeps what PCAM is for: the side face of a pressed edge, whose upper nodes are a
// face height off the road, adds nothing even with the default pcam_gap (its projection on the
// road normal vanishes, and a tilted side face gets w(1/2) = 4.5e-5).
TEST(Pcam, TiltedSideFaceAddsNothingWithTheDefaultShare) {
  Faces s;
  // bottom face 0 3 2 1 at z = 0; a side face leaning out by 30 degrees from node 0, 1 up to
  // z = cos 30 (a tapered block's side)
  const double c30 = std::cos(M_PI / 6), s30 = 0.5;
  s.x0 = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, -s30, c30, 0, -s30, c30};
  s.u.assign(18, 0.0);
  for (int a = 0; a < 4; ++a) s.u[3 * a + 2] = -1e-6;
  s.v.assign(18, 0.0);
  s.mass.assign(6, 1.0);
  s.f.assign(18, 0.0);
  s.faces = {{0, 3, 2, 1}, {0, 1, 4, 5}};
  auto pair = make_pair(s, true, 20.0, 0.0, grip::ContactParams().pcam_gap);
  pair.apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
             [](double*, int) {});
  // node 0: bottom 1/4, plus the side face's projection s30/4 times w(1/2)
  const double expect = 0.25 + 0.25 * s30 * std::exp(-10.0);
  EXPECT_NEAR(pair.area_pcam()[0], expect, 1e-9);
  EXPECT_GT(pair.area_nodal()[0], 0.49);  // nodal: bottom + side, 1/4 + 1/4
}

TEST(Pcam, PenetratedFloorOfANodeWhoseFacesAreAllLifted) {
  // A unit face with node 0 pressed g0 = 1e-3 below the plane and the other three g1 = 3e-3
  // above it (an edge node whose neighbours lifted): the gap is linear along the edges 0-1 and
  // 0-3, below the plane up to t = g0 / (g0 + g1) = 1/4 of each; node 0's quarter face spans
  // half of each edge, so (2 t)^2 = 1/4 of it is below: the floor is 1/4 x 1/4 = 1/16 of the
  // face (its projection is 1 - O(1e-6)). PCAM alone (the binary count: phi = 1/4) gives
  // w(1/4)/4 = 7.6e-8. With every node in contact the floor is the projected quarter, which
  // is PCAM's own area (w = 1): the floor then changes nothing.
  const double g0 = 1e-3, g1 = 3e-3;
  Faces s;
  s.x0 = {0, 0, g1, 1, 0, g1, 1, 1, g1, 0, 1, g1};
  s.u.assign(12, 0.0);
  s.u[2] = -g1 - g0;
  s.v.assign(12, 0.0);
  s.mass.assign(4, 1.0);
  s.f.assign(12, 0.0);
  s.faces = {{0, 1, 2, 3}};
  auto plain = make_pair(s, true, 20.0, 0.0, 1e-4, false);
  auto floored = make_pair(s, true, 20.0, 0.0, 1e-4, true);
  for (auto* p : {&plain, &floored})
    p->apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
             [](double*, int) {});
  const double t = g0 / (g0 + g1), expect = std::pow(std::min(1.0, 2 * t), 2) / 4;
  EXPECT_NEAR(plain.area_pcam()[0], std::exp(-15.0) / 4, 1e-6 * std::exp(-15.0));
  EXPECT_NEAR(floored.area_pcam()[0], expect, 1e-5 * expect);
  grip::test::record("PCAM penetrated floor, one node of a unit face pressed 1 mm, 3 lifted 3 mm",
                     "node area / (2 g0/(g0+g1))^2/4 - 1",
                     std::abs(floored.area_pcam()[0] / expect - 1), 1e-5)
      .note("the quarter face's part below the plane by linear gaps; PCAM alone 7.6e-8");
  // all four nodes in: the floor is PCAM's area itself
  for (int a = 0; a < 4; ++a) s.u[3 * a + 2] = -g1 - g0;
  auto all_in = make_pair(s, true, 20.0, 0.0, 1e-4, true);
  auto all_in_plain = make_pair(s, true, 20.0, 0.0, 1e-4, false);
  for (auto* p : {&all_in, &all_in_plain})
    p->apply(s.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
             [](double*, int) {});
  for (int a = 0; a < 4; ++a)
    EXPECT_NEAR(all_in.area_pcam()[a], all_in_plain.area_pcam()[a], 1e-15);
  // a side face rising from a pressed bottom node: its upper nodes are a face height off the
  // plane, so its penetrated part is g0/(g0 + 1) of it: the floor adds 1e-3 of its projection
  Faces w;
  const double c30 = std::cos(M_PI / 6), s30 = 0.5;
  w.x0 = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, -s30, c30, 0, -s30, c30};
  w.u.assign(18, 0.0);
  for (int a = 0; a < 4; ++a) w.u[3 * a + 2] = -g0;
  w.v.assign(18, 0.0);
  w.mass.assign(6, 1.0);
  w.f.assign(18, 0.0);
  w.faces = {{0, 3, 2, 1}, {0, 1, 4, 5}};
  auto side = make_pair(w, true, 20.0, 0.0, grip::ContactParams().pcam_gap, true);
  side.apply(w.x0.data(), w.u.data(), w.v.data(), 1e-6, 0.0, nullptr, w.f.data(),
             [](double*, int) {});
  // bottom 1/4 in full; the side face's quarter at node 0: edge 0-1 on the plane (t = 1), edge
  // 0-5 up the face (2 t = 2 g0/(g0 + c30 + g0)); the max of PCAM and the floor per node
  const double t_up = 2 * g0 / (c30 + g0 + g0);
  const double geo = 0.25 + 0.25 * s30 * t_up, pcam = 0.25 + 0.25 * s30 * std::exp(-10.0);
  EXPECT_NEAR(side.area_pcam()[0], std::max(geo, pcam), 1e-6);
  EXPECT_LT(side.area_pcam()[0], 0.2505);  // the side face still adds almost nothing
}

}  // namespace

// Requirement: the box and tapered_block generators give the named node sets
// and surfaces bottom top xmin xmax ymin ymax sides, outward face normals, optional z grading
// towards the bottom, and valid (positive-volume) elements.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"

namespace {

// Vector area of a quad (half the cross product of its diagonals): exact for a planar quad.
std::array<double, 3> area(const grip::Mesh& m, const std::array<int, 4>& f) {
  const double* x = m.x0.data();
  double d1[3], d2[3];
  for (int k = 0; k < 3; ++k) {
    d1[k] = x[3 * f[2] + k] - x[3 * f[0] + k];
    d2[k] = x[3 * f[3] + k] - x[3 * f[1] + k];
  }
  return {0.5 * (d1[1] * d2[2] - d1[2] * d2[1]), 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]),
          0.5 * (d1[0] * d2[1] - d1[1] * d2[0])};
}

TEST(Mesh, BoxCountsSetsAndOutwardNormals) {
  const grip::Mesh m = grip::make_box({0.02, 0.01, 0.005}, {4, 2, 3});
  EXPECT_EQ(m.num_nodes(), 5 * 3 * 4);
  EXPECT_EQ(m.num_elements(), 24);
  EXPECT_NO_THROW(grip::check_mesh(m, "box"));
  const struct {
    const char* name;
    int axis;
    double sign;
    size_t faces;
    double A;
  } cases[] = {{"bottom", 2, -1, 8, 0.02 * 0.01}, {"top", 2, 1, 8, 0.02 * 0.01},
               {"xmin", 0, -1, 6, 0.01 * 0.005},  {"xmax", 0, 1, 6, 0.01 * 0.005},
               {"ymin", 1, -1, 12, 0.02 * 0.005}, {"ymax", 1, 1, 12, 0.02 * 0.005}};
  for (const auto& c : cases) {
    const auto& s = m.surfaces.at(c.name);
    ASSERT_EQ(s.faces.size(), c.faces) << c.name;
    double total = 0;
    for (const auto& f : s.faces) {
      const auto a = area(m, f);
      total += c.sign * a[c.axis];
      EXPECT_GT(c.sign * a[c.axis], 0) << c.name;  // outward
    }
    EXPECT_NEAR(total, c.A, 1e-12 * c.A) << c.name;
  }
  EXPECT_EQ(m.surfaces.at("sides").faces.size(), 36u);
  // node sets of the surfaces: bottom has all z = 0 nodes; sides = the lateral boundary nodes
  EXPECT_EQ(m.node_sets.at("bottom").size(), 15u);
  for (int n : m.node_sets.at("bottom")) EXPECT_EQ(m.x0[3 * n + 2], 0.0);
  // lateral boundary of the 5 x 3 node grid: 15 - 3 interior = 12 nodes per level, 4 levels
  EXPECT_EQ(m.node_sets.at("sides").size(), 48u);
}

TEST(Mesh, ZGradingRefinesTowardsTheBottom) {
  const double grading = 4.0;
  const grip::Mesh m = grip::make_box({1, 1, 1}, {1, 1, 5}, grading);
  // heights of the cells from the z of nodes 0, 4, 8, ... on the x = y = min column
  std::vector<double> z;
  for (int k = 0; k <= 5; ++k) z.push_back(m.x0[3 * (4 * k) + 2]);
  EXPECT_DOUBLE_EQ(z.front(), 0.0);
  EXPECT_DOUBLE_EQ(z.back(), 1.0);
  const double q = std::pow(grading, 1.0 / 4);
  for (int k = 1; k < 5; ++k) EXPECT_NEAR((z[k + 1] - z[k]) / (z[k] - z[k - 1]), q, 1e-12);
  EXPECT_NEAR((z[5] - z[4]) / (z[1] - z[0]), grading, 1e-12);
}

TEST(Mesh, TaperedBlockTopSize) {
  const grip::Mesh m = grip::make_tapered_block({0.02, 0.02, 0.01}, {0.012, 0.016}, {4, 4, 2});
  EXPECT_NO_THROW(grip::check_mesh(m, "tapered"));
  double top = 0, bottom = 0;
  for (const auto& f : m.surfaces.at("top").faces) top += area(m, f)[2];
  for (const auto& f : m.surfaces.at("bottom").faces) bottom -= area(m, f)[2];
  EXPECT_NEAR(top, 0.012 * 0.016, 1e-15);
  EXPECT_NEAR(bottom, 0.02 * 0.02, 1e-15);
  // side faces lean inwards: the xmax normals have a positive z component
  for (const auto& f : m.surfaces.at("xmax").faces) EXPECT_GT(area(m, f)[2], 0.0);
}

TEST(Mesh, InvertedElementIsAnInputError) {
  grip::Mesh m = grip::make_box({1, 1, 1}, {1, 1, 1});
  std::swap(m.hex[0][0], m.hex[0][4]);
  try {
    grip::check_mesh(m, "file.msh");
    FAIL() << "no throw";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file.msh: element 0 is inverted"), std::string::npos)
        << e.what();
  }
}

TEST(Partition, EveryElementOnceNodesOwnedOnce) {
  const grip::Mesh m = grip::make_box({0.03, 0.02, 0.01}, {6, 4, 3});
  std::vector<int> owned(m.num_nodes(), 0), elems(m.num_elements(), 0);
  for (int r = 0; r < 3; ++r) {
    const grip::LocalMesh lm = grip::distribute(m, r, 3);
    for (int i = 0; i < lm.num_owned; ++i) owned[lm.node_gid[i]]++;
    for (long long e : lm.elem_gid) elems[e]++;
    EXPECT_GT(lm.hex.size(), 20u);  // balanced: 72 elements over 3 parts (24 each)
    EXPECT_LT(lm.hex.size(), 28u);
    // local connectivity maps back to the global one
    for (size_t e = 0; e < lm.hex.size(); ++e)
      for (int a = 0; a < 8; ++a) EXPECT_EQ(lm.node_gid[lm.hex[e][a]], m.hex[lm.elem_gid[e]][a]);
  }
  for (int c : owned) EXPECT_EQ(c, 1);
  for (int c : elems) EXPECT_EQ(c, 1);
}

}  // namespace

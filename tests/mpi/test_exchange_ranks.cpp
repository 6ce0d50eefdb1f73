// NodeExchange on the ranks of the job (2 in ctest): the per-step calls against what they must
// give, computed from the replicated mesh (every rank can build every rank's LocalMesh).
// - sum_to_owned: every holder of a node (owner or ghost) contributes gid + 1000 * rank; the
//   owner must end with the sum over exactly the ranks that hold the node (exact: integers).
// - owned_to_ghosts({u, v}, 3): each ghost must get its owner's values (exact copies).
// - sum_and_max: the same sums and maxima as sum() and max() (exact: small integers), and a NaN
//   maximum on one rank is NaN on every rank.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

#include "mesh/mesh.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

namespace {

struct Partitioned {
  grip::Mesh mesh = grip::make_box({0.03, 0.02, 0.01}, {6, 4, 3});
  int rank = 0, size = 1;
  grip::LocalMesh lm;
  std::map<long long, std::vector<int>> holders;  // global node -> ranks that have it locally
  Partitioned() {
    std::tie(rank, size) = grip::NodeExchange::rank_and_size(false);
    lm = grip::distribute(mesh, rank, size);
    for (int r = 0; r < size; ++r) {
      const grip::LocalMesh other = grip::distribute(mesh, r, size);
      for (long long g : other.node_gid) holders[g].push_back(r);
    }
  }
};

TEST(ExchangeRanks, SumToOwnedAddsEveryHoldersContribution) {
  Partitioned s;
  ASSERT_GE(s.size, 2) << "run on 2 or more ranks";
  grip::NodeExchange ex(s.lm, false);
  const int n = s.lm.num_local();
  std::vector<double> f(3 * size_t(n));
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) f[3 * i + c] = double(s.lm.node_gid[i]) + 1000.0 * s.rank + c;
  ex.sum_to_owned(f.data(), 3);
  int shared = 0;
  for (int i = 0; i < s.lm.num_owned; ++i) {
    const long long g = s.lm.node_gid[i];
    const auto& h = s.holders.at(g);
    shared += h.size() > 1;
    for (int c = 0; c < 3; ++c) {
      double want = 0;
      for (int r : h) want += double(g) + 1000.0 * r + c;
      ASSERT_EQ(f[3 * i + c], want) << "node " << g << " component " << c;
    }
  }
  std::printf("  rank %d: %d owned nodes, %d of them shared\n", s.rank, s.lm.num_owned, shared);
}

TEST(ExchangeRanks, GhostsGetTheirOwnersValues) {
  Partitioned s;
  grip::NodeExchange ex(s.lm, false);
  const int n = s.lm.num_local();
  std::vector<double> u(3 * size_t(n), -1.0), v(3 * size_t(n), -1.0);
  for (int i = 0; i < s.lm.num_owned; ++i)
    for (int c = 0; c < 3; ++c) {
      u[3 * i + c] = 3.0 * s.lm.node_gid[i] + c;
      v[3 * i + c] = -(3.0 * s.lm.node_gid[i] + c) - 0.5;
    }
  ex.owned_to_ghosts({u.data(), v.data()}, 3);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(u[3 * i + c], 3.0 * s.lm.node_gid[i] + c) << "local node " << i;
      ASSERT_EQ(v[3 * i + c], -(3.0 * s.lm.node_gid[i] + c) - 0.5) << "local node " << i;
    }
  std::printf("  rank %d: %d ghosts updated\n", s.rank, n - s.lm.num_owned);
}

TEST(ExchangeRanks, SumAndMaxIsSumAndMax) {
  Partitioned s;
  grip::NodeExchange ex(s.lm, false);
  double sums[5], maxima[3], sums_ref[5], maxima_ref[3];
  for (int i = 0; i < 5; ++i) sums[i] = sums_ref[i] = s.rank + 10.0 * i;
  for (int j = 0; j < 3; ++j) maxima[j] = maxima_ref[j] = (j == 1 ? -1.0 : 1.0) * (s.rank + j);
  ex.sum(sums_ref, 5);
  ex.max(maxima_ref, 3);
  ex.sum_and_max(sums, 5, maxima, 3);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(sums[i], sums_ref[i]) << "sum " << i;
  for (int j = 0; j < 3; ++j) EXPECT_EQ(maxima[j], maxima_ref[j]) << "max " << j;
  EXPECT_EQ(sums[2], 20.0 * s.size + s.size * (s.size - 1) / 2.0);
  // a NaN on the last rank only: every rank gets NaN in that entry, the others unchanged
  double sums2[1] = {1.0}, max2[2] = {s.rank == s.size - 1 ? std::nan("") : 0.0, double(s.rank)};
  ex.sum_and_max(sums2, 1, max2, 2);
  EXPECT_TRUE(std::isnan(max2[0]));
  EXPECT_EQ(max2[1], s.size - 1.0);
  EXPECT_EQ(sums2[0], double(s.size));
}

}  // namespace

// Requirement, on 2 ranks: a new run into a directory removes the checkpoint an earlier run left
// there, so that a later --restart cannot join the two runs; a restart records where it
// continued from (summary.json restarted_from) and its fields.xdmf names the frames before the
// checkpoint as well as its own. Scene: the PCAM paper's sliding block to 6 ms, checkpoints
// every 2 ms, frames every 3 ms.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "nlohmann/json.hpp"

namespace fs = std::filesystem;

namespace {

grip::Json scene() {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/paper/block_sliding.yaml");
  s["time"]["end"] = 0.006;
  s["output"]["checkpoint_interval"] = 0.002;
  s["output"]["checkpoint_at_end"] = false;  // restart from the interval checkpoint
  s["output"]["history_interval"] = 1e-4;
  return grip::resolve_scene(s);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> xdmf_times(const fs::path& dir) {
  const std::string x = slurp(dir / "fields.xdmf");
  std::vector<double> t;
  const std::string key = "<Time Value=\"";
  for (size_t p = 0; (p = x.find(key, p)) != std::string::npos; p += key.size())
    t.push_back(std::stod(x.substr(p + key.size())));
  return t;
}

const fs::path kBase = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "restart_outputs_ranks";

}  // namespace

TEST(RestartOutputsRanks, ANewRunLeavesNoCheckpointOfAnEarlierRun) {
  const auto comm = Tpetra::getDefaultComm();
  if (comm->getRank() == 0) fs::remove_all(kBase / "splice");
  comm->barrier();
  grip::RunOptions into;
  into.output_dir = (kBase / "splice" / "run").string();
  grip::run_scene(scene(), into);
  comm->barrier();
  ASSERT_TRUE(fs::exists(kBase / "splice" / "run" / "checkpoint" / "checkpoint.h5"));
  grip::Json other = scene();  // same mesh and names: the fingerprint would match
  other["contact"]["friction"]["mu0"] = 0.9;
  other["output"]["checkpoint_interval"] = 0.0;
  grip::run_scene(other, into);
  comm->barrier();
  EXPECT_FALSE(fs::exists(kBase / "splice" / "run" / "checkpoint"));
  grip::RunOptions re;
  re.write_files = false;
  re.restart_dir = into.output_dir;
  std::string what;
  try {
    grip::run_scene(other, re);
  } catch (const grip::InputError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("no checkpoint ("), std::string::npos)
      << "rank " << comm->getRank() << ": '" << what << "'";
}

TEST(RestartOutputsRanks, RestartRecordsWhereItContinuedAndNamesEveryFrame) {
  const auto comm = Tpetra::getDefaultComm();
  if (comm->getRank() == 0) fs::remove_all(kBase / "frames");
  comm->barrier();
  grip::RunOptions full;
  full.output_dir = (kBase / "frames" / "full").string();
  const grip::RunResult a = grip::run_scene(scene(), full);
  comm->barrier();
  grip::RunOptions re;
  re.output_dir = (kBase / "frames" / "re").string();
  re.restart_dir = full.output_dir;
  const grip::RunResult b = grip::run_scene(scene(), re);
  comm->barrier();
  EXPECT_EQ(b.ranks, 2);
  // the same ranks: the continued history is the uninterrupted one byte for byte
  EXPECT_EQ(slurp(kBase / "frames" / "re" / "history.csv"),
            slurp(kBase / "frames" / "full" / "history.csv"));
  // frames at 0 and 3 ms from before the checkpoint (4 ms), 6 ms after it
  const auto ta = xdmf_times(kBase / "frames" / "full");
  ASSERT_EQ(ta.size(), 3u);
  EXPECT_EQ(xdmf_times(kBase / "frames" / "re"), ta);
  std::ifstream in(kBase / "frames" / "re" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  ASSERT_TRUE(s.contains("restarted_from")) << s.dump();
  EXPECT_EQ(s["restarted_from"]["directory"], full.output_dir);
  EXPECT_GE(s["restarted_from"]["time"].get<double>(), 0.004);
  EXPECT_LT(s["restarted_from"]["time"].get<double>(), 0.004 + 1e-5);  // steps of about 2.7 us
  EXPECT_LE(s["restarted_from"]["step"].get<int>(), b.history.front()[a.column("step")]);
  EXPECT_GT(s["restarted_from"]["step"].get<int>(), 1000);
}

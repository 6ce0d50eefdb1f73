// Checkpoint and restart of a Simulation (docs/theory.md section 5d).
#include <mpi.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "app/simulation_impl.hpp"

namespace grip {

// Checkpoints (output.checkpoint_interval): the state at the top of a step in one HDF5 file of
// named datasets (output/checkpoint_file.hpp), written by rank 0: the nodal fields and the
// contact state in global node order, the loop's and the objects' state by name, and the
// thermal unknowns per node. --restart loads it and continues the loop: on the same number of
// ranks the restarted run repeats the uninterrupted one bit for bit; on another number the
// mechanics repeat it to round-off, and the thermal model (restarted from the same unknowns
// per node) to the agreement of uninterrupted runs on those numbers of ranks.
std::string Simulation::checkpoint_path(const std::string& dir) const {
  return dir + "/checkpoint/checkpoint.h5";
}

std::map<std::string, std::string> Simulation::fingerprint() const {
  auto names = [](const auto& list, auto name) {
    std::string s;
    for (const auto& x : list) s += (s.empty() ? "" : ",") + name(x);
    return s;
  };
  std::map<std::string, std::string> f;
  f["nodes"] = std::to_string(lm_.global_nodes);
  f["elements"] = std::to_string(lm_.global_elements);
  f["parts"] = names(block_->parts(), [](const auto& p) { return p.name; });
  f["constraints"] = names(constraints_, [](const auto& c) { return c->name(); });
  f["contact pairs"] =
      names(pairs_, [](const auto& p) { return p.name.empty() ? "(one)" : p.name; });
  f["thermal"] = thermal_ ? "on" : "off";
  if (thermal_) {
    // what the thermal unknowns and totals of the checkpoint mean: the heat stored is
    // rho c (T - T0) over the columns, the heat to the road (1 - beta) times the dissipation;
    // a restart with other values would mix the two (the road, air and solver keys may change)
    const Json& th = scene_.at("thermal");
    auto text = [](const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
    for (const char* k :
         {"model", "conductivity", "density", "specific_heat", "initial_temperature"})
      f[std::string("thermal.") + k] = text(th.at(k));
    const std::string model = th.at("model"), partition = th.at("partition").at("type");
    f["thermal.partition.type"] = partition;
    const char* share = partition == "fixed" ? "beta" : "road_effusivity";
    f[std::string("thermal.partition.") + share] = text(th.at("partition").at(share));
    for (const auto& [k, v] : th.at(model).items()) f["thermal." + model + "." + k] = text(v);
    f["thermal slave faces"] = std::to_string(slave_faces_global_.size());
  }
  return f;
}

void Simulation::write_checkpoint() {
  const bool root = ex_->rank() == 0;
  CheckpointFile ck;
  std::vector<double> bu, bv;
  const double* U = ex_->gather_nodes(nf_.u.data(), 3, bu);
  const double* V = ex_->gather_nodes(nf_.v.data(), 3, bv);
  const size_t N3 = 3 * size_t(lm_.global_nodes);
  if (root) {
    ck.put("nodal.u", std::vector<double>(U, U + N3));
    ck.put("nodal.v", std::vector<double>(V, V + N3));
    ck.put("loop",
           {ls_.t, double(ls_.step), ls_.dt_prev, ls_.next_hist, ls_.next_field, ls_.next_sync,
            ls_.dt_min, ls_.dt_max, ls_.warned_dt ? 1.0 : 0.0, double(ls_.energy_rows_over)});
    std::vector<double> l;
    ledger_.save(l);
    ck.put("ledger", l);
    ck.put("indicators", {res_.max_energy_error, res_.max_penetration, res_.max_hourglass_share,
                          res_.dt_initial, double(res_.dt_element)});
    for (const auto& c : constraints_) {
      std::vector<double> b;
      c->save(b);
      if (!b.empty()) ck.put("constraint." + c->name(), b);
    }
    if (exact_) {
      std::vector<double> b;
      exact_->save(b);
      ck.put("history.exact_times", b);
    }
    const Json& win = scene_.at("output").at("average_window");
    ck.put("output.average_window", {win.at("start").get<double>(), win.at("end").get<double>()});
    for (const auto& [key, value] : fingerprint()) ck.put_text("scene " + key, value);
    ck.put_text("ranks", std::to_string(ex_->size()));
  }
  if (block_->viscoelastic()) {
    // the Prony branches per global element (restarts on another number of ranks)
    const int ns = block_->state_size();
    std::vector<double> local(ns * size_t(block_->num_elements())), buf;
    block_->export_state(local.data());
    const double* G = ex_->gather_elements(local.data(), ns, buf);
    if (root)
      ck.put("elements.viscoelastic", std::vector<double>(G, G + ns * size_t(lm_.global_elements)));
  }
  constexpr int kc = ContactPair::kStateComponents;
  for (const auto& p : pairs_) {
    std::vector<double> local(kc * size_t(lm_.num_local())), buf;
    p.pair->export_state(local.data());
    const double* G = ex_->gather_nodes(local.data(), kc, buf);
    if (root)
      ck.put("contact." + (p.name.empty() ? std::string("pair") : p.name),
             std::vector<double>(G, G + kc * size_t(lm_.global_nodes)));
  }
  if (thermal_) {
    // the thermal unknowns per node in global node order, the scalars, each rank's banks
    const int nc = thermal_->node_components();
    std::vector<double> local(nc * size_t(lm_.num_local())), buf;
    thermal_->export_nodes(local.data(), lm_.num_local());
    const double* G = ex_->gather_nodes(local.data(), nc, buf);
    const std::array<double, 5> mine = thermal_->banks();
    std::vector<double> banks(root ? 5 * size_t(ex_->size()) : 0);
    MPI_Gather(mine.data(), 5, MPI_DOUBLE, banks.data(), 5, MPI_DOUBLE, 0,
               opt_.serial ? MPI_COMM_SELF : MPI_COMM_WORLD);
    if (root) {
      ck.put("thermal.nodes", std::vector<double>(G, G + nc * size_t(lm_.global_nodes)));
      ck.put("thermal.scalars", thermal_->scalars());
      ck.put("thermal.banks", banks);
    }
  }
  if (root) {
    std::filesystem::create_directories(out_dir_ + "/checkpoint");
    ck.write(checkpoint_path(out_dir_));
  }
}

// Loads the checkpoint of opt_.restart_dir; returns the time it was written at.
double Simulation::read_checkpoint() {
  const std::string& dir = opt_.restart_dir;
  const std::string f = checkpoint_path(dir);
  if (!std::filesystem::exists(f)) {
    if (std::filesystem::exists(dir + "/checkpoint/rank_0_of_1.bin") ||
        std::filesystem::exists(dir + "/checkpoint/rank_0_of_2.bin"))
      throw InputError(
          fmt::format("--restart {}: the checkpoint is of an older format (one .bin "
                      "file per rank); run the scene again to write one",
                      dir));
    throw InputError(fmt::format("--restart {}: no checkpoint ({})", dir, f));
  }
  CheckpointFile ck;
  try {
    ck = CheckpointFile::read(f);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("--restart {}: {}", dir, e.what()));
  }
  if (ck.format() != CheckpointFile::kFormat)
    throw InputError(fmt::format("--restart {}: checkpoint format {}, this grip reads format {}",
                                 dir, ck.format(), CheckpointFile::kFormat));
  for (const auto& [key, mine] : fingerprint()) {
    const std::string theirs = ck.text("scene " + key);
    if (theirs != mine)
      throw InputError(
          fmt::format("--restart {}: the checkpoint is of another scene: {} {} (this "
                      "scene: {}){}",
                      dir, key, theirs.empty() ? "none" : theirs, mine,
                      key.rfind("thermal.", 0) == 0
                          ? "; the checkpoint's temperatures and heat totals hold for its own "
                            "thermal material, partition and discretisation"
                          : ""));
  }
  const int ranks = std::stoi(ck.text("ranks").empty() ? "0" : ck.text("ranks"));
  try {
    const auto& loop = ck.get("loop");
    ls_.t = loop.at(0);
    ls_.step = static_cast<int>(loop.at(1));
    ls_.dt_prev = loop.at(2);
    ls_.next_hist = loop.at(3);
    ls_.next_field = loop.at(4);
    ls_.next_sync = loop.at(5);
    ls_.dt_min = loop.at(6);
    ls_.dt_max = loop.at(7);
    ls_.warned_dt = loop.at(8) != 0;
    ls_.energy_rows_over = static_cast<int>(loop.at(9));
    ledger_.load(ck.get("ledger"));
    if (exact_ && ck.has("history.exact_times"))
      exact_->load(ck.get("history.exact_times"),
                   res_.columns.size() + (probes_ ? Probes::kValues * size_t(probes_->size()) : 0));
    const auto& ind = ck.get("indicators");
    res_.max_energy_error = ind.at(0);
    res_.max_penetration = ind.at(1);
    res_.max_hourglass_share = ind.at(2);
    res_.dt_initial = ind.at(3);
    res_.dt_element = static_cast<long long>(ind.at(4));
    const auto& U = ck.get("nodal.u");
    const auto& V = ck.get("nodal.v");
    for (int i = 0; i < lm_.num_local(); ++i)
      for (int d = 0; d < 3; ++d) {
        nf_.u[3 * i + d] = U.at(3 * size_t(lm_.node_gid[i]) + d);
        nf_.v[3 * i + d] = V.at(3 * size_t(lm_.node_gid[i]) + d);
      }
    for (auto& c : constraints_)
      if (ck.has("constraint." + c->name())) {
        size_t pos = 0;
        c->load(ck.get("constraint." + c->name()), pos);
      }
    if (block_->viscoelastic()) {
      const size_t ns = block_->state_size();
      const auto& G = ck.get("elements.viscoelastic");
      if (G.size() != ns * size_t(lm_.global_elements))
        throw InputError(fmt::format(
            "--restart {}: the checkpoint is of another scene: {} viscoelastic values per "
            "element (this scene: {})",
            dir, G.size() / std::max<size_t>(1, lm_.global_elements), ns));
      std::vector<double> local(ns * size_t(block_->num_elements()));
      for (int e = 0; e < block_->num_elements(); ++e)
        std::copy(&G[ns * size_t(lm_.elem_gid[e])], &G[ns * size_t(lm_.elem_gid[e])] + ns,
                  &local[ns * size_t(e)]);
      block_->import_state(local.data());
    }
    constexpr int kc = ContactPair::kStateComponents;
    for (auto& p : pairs_) {
      const auto& G = ck.get("contact." + (p.name.empty() ? std::string("pair") : p.name));
      std::vector<double> local(kc * size_t(lm_.num_local()));
      for (int i = 0; i < lm_.num_local(); ++i)
        for (int k = 0; k < kc; ++k)
          local[kc * size_t(i) + k] = G.at(kc * size_t(lm_.node_gid[i]) + k);
      p.pair->import_state(local.data());
    }
    // output.average_window changed at the restart: a window that starts after the checkpoint
    // starts afresh; one that started before it cannot (its sums before the checkpoint are the
    // old window's, or none)
    {
      const Json& win = scene_.at("output").at("average_window");
      const double w0 = win.at("start"), w1 = win.at("end");
      const std::vector<double> old = ck.has("output.average_window")
                                          ? ck.get("output.average_window")
                                          : std::vector<double>{0.0, 0.0};
      const bool on = !pairs_.empty() && pairs_.front().pair->has_window();
      if (on && (old.at(0) != w0 || old.at(1) != w1)) {
        if (w0 < ls_.t * (1 - 1e-12))
          throw InputError(fmt::format(
              "scene.output.average_window: [{:.6g}, {:.6g}] s differs from the checkpoint's "
              "{} and starts before its time {:.6g} s: the window's sums before the checkpoint "
              "are not known (a restart can change a window that starts after it)",
              w0, w1,
              old.at(0) > 0 || old.at(1) > 0
                  ? fmt::format("[{:.6g}, {:.6g}] s", old.at(0), old.at(1))
                  : std::string("(none)"),
              ls_.t));
        for (auto& p : pairs_) p.pair->reset_window();
      }
    }
    if (thermal_) {
      const int nc = thermal_->node_components();
      const auto& G = ck.get("thermal.nodes");
      if (G.size() != nc * size_t(lm_.global_nodes))
        throw InputError(fmt::format(
            "--restart {}: the checkpoint is of another scene: {} thermal unknowns per node "
            "(this scene: {})",
            dir, G.size() / std::max<size_t>(1, lm_.global_nodes), nc));
      std::vector<double> local(nc * size_t(lm_.num_local()));
      for (int i = 0; i < lm_.num_local(); ++i)
        for (int k = 0; k < nc; ++k)
          local[nc * size_t(i) + k] = G[nc * size_t(lm_.node_gid[i]) + k];
      // each rank's share of the banks; on another number of ranks rank 0 takes their sums
      const auto& B = ck.get("thermal.banks");
      std::array<double, 5> banks{};
      if (ranks == ex_->size()) {
        for (int j = 0; j < 5; ++j) banks[j] = B.at(5 * size_t(ex_->rank()) + j);
      } else if (ex_->rank() == 0) {
        for (size_t r = 0; r < B.size() / 5; ++r)
          for (int j = 0; j < 5; ++j) banks[j] += B[5 * r + j];
      }
      thermal_->import_state(local.data(), ck.get("thermal.scalars"), banks, T_node_.data());
    }
  } catch (const InputError&) {
    throw;  // a mismatch of the scene and the checkpoint, named
  } catch (const std::exception& e) {
    throw InputError(fmt::format("--restart {}: checkpoint incomplete: {}", dir, e.what()));
  }
  return ls_.t;
}

}  // namespace grip

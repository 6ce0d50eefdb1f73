#pragma once
// Node histories (scene.output.probes): named probes, each every node of a node set or the node
// nearest to a point of the reference configuration, sampled at every history row into
// probes.csv (docs/theory.md section 7). The values of a probe node come from the rank that owns
// it; every rank takes part in the sum that brings them to all, and rank 0 writes.
#include <string>
#include <vector>

#include "app/step_objects.hpp"
#include "contact/contact_pair.hpp"
#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

namespace grip {

class Probes {
 public:
  /// Values per probe node and row: ux uy uz vx vy vz contact_pressure slip_rate
  /// surface_temperature.
  static constexpr int kValues = 9;
  /// The columns of probes.csv: time, probe, node, then the kValues values.
  static const std::vector<std::string>& columns();
  /// The index among the kValues values of the value named `name` (ux ... surface_temperature),
  /// or -1; value_names(): those names, comma-separated (for messages).
  static int value_index(const std::string& name);
  static std::string value_names();

  /// From scene.output.probes (validated; may be empty). Throws InputError naming the probe's
  /// key path: both or neither of `nodes` and `at`, an unknown or empty node set, a name that
  /// cannot stand in a CSV field. T_default: the temperature without a contact block.
  Probes(const Json& probes, const Mesh& mesh, const LocalMesh& lm, double T_default);

  bool empty() const { return gid_.empty(); }
  /// probe nodes: rows per history step
  int size() const { return static_cast<int>(gid_.size()); }
  const std::string& probe_name(int k) const { return names_[probe_[k]]; }
  long long node(int k) const { return gid_[k]; }
  /// the probes' names, in the order of means()
  const std::vector<std::string>& names() const { return names_; }
  /// out[p][kValues]: the mean over probe p's nodes of values ([size()][kValues], from sample)
  void means(const double* values, double* out) const;

  /// The contact pairs whose slave nodes the probes may be (call once, after they are built).
  void attach(const std::vector<ContactPair*>& pairs);

  /// Collective: the values at t(n) of every probe node, [size()][kValues], on every rank.
  /// v(n) = v(n-1/2) + w_prev (v(n+1/2) - v(n-1/2)), as the kinetic energy of the history;
  /// T_node: the local nodes' surface temperatures (null without a contact block).
  const std::vector<double>& sample(const NodalFields& nf, double w_prev, const double* T_node,
                                    NodeExchange& ex);

  /// summary.json "probes": per probe its node set and node count, or its point, the node
  /// chosen and its distance.
  Json summary() const;

 private:
  std::vector<std::string> names_;
  Json summary_ = Json::object();
  // per probe node
  std::vector<int> node_count_;  ///< per probe: its number of nodes
  std::vector<int> probe_;       ///< index into names_
  std::vector<long long> gid_;   ///< global node id
  std::vector<int> local_;       ///< local id on this rank if owned here, else -1
  std::vector<int> pair_begin_;  ///< slave entries of node k: [pair_begin_[k], pair_begin_[k+1])
  std::vector<int> pair_of_, slave_of_;
  std::vector<ContactPair*> pairs_;
  double T_default_;
  std::vector<double> values_;
};

/// probes.csv: a header, then one row per probe node and history row; the rows of one history
/// row are written with one write(2), so a killed run keeps every finished history row whole.
class ProbeWriter {
 public:
  /// earlier: a probes.csv to copy the rows before time `before` from (a restart), or "".
  ProbeWriter(const std::string& path, const Probes& probes, const std::string& earlier,
              double before);
  ~ProbeWriter();
  ProbeWriter(const ProbeWriter&) = delete;
  ProbeWriter& operator=(const ProbeWriter&) = delete;
  /// values: [probes.size()][Probes::kValues]
  void write(double t, const double* values);

 private:
  void put(const std::string& text);
  int fd_ = -1;
  std::string path_;
  const Probes& probes_;
  std::string buffer_;
};

}  // namespace grip

// Node histories (scene.output.probes) and probes.csv; docs/theory.md section 7.
#include "app/probes.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

const std::vector<std::string>& Probes::columns() {
  static const std::vector<std::string> c = {"time",      "probe",
                                             "node",      "ux",
                                             "uy",        "uz",
                                             "vx",        "vy",
                                             "vz",        "contact_pressure",
                                             "slip_rate", "surface_temperature"};
  return c;
}

Probes::Probes(const Json& probes, const Mesh& mesh, const LocalMesh& lm, double T_default)
    : T_default_(T_default) {
  std::vector<int> local_of(lm.global_nodes, -1);  // owned nodes of this rank
  for (int i = 0; i < lm.num_owned; ++i) local_of[lm.node_gid[i]] = i;
  const int N = mesh.num_nodes();
  for (auto it = probes.begin(); it != probes.end(); ++it) {
    const std::string& name = it.key();
    const std::string path = "scene.output.probes." + name;
    const Json& p = it.value();
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
      throw InputError(fmt::format(
          "{}: a probe name must be a non-empty name without commas, quotes or line breaks "
          "(it is a field of probes.csv)",
          path));
    const bool by_set = p.contains("nodes"), by_point = p.contains("at");
    if (by_set == by_point)
      throw InputError(fmt::format(
          "{}: give either nodes (a node set: every node of it) or at ([x, y, z]: the node "
          "nearest to that point), {}",
          path, by_set ? "not both" : "got neither"));
    const int k = static_cast<int>(names_.size());
    names_.push_back(name);
    std::vector<long long> ids;
    if (by_set) {
      const std::string set = p.at("nodes");
      auto s = mesh.node_sets.find(set);
      if (s == mesh.node_sets.end()) {
        std::string known;
        for (const auto& [key, v] : mesh.node_sets) known += (known.empty() ? "" : ", ") + key;
        throw InputError(
            fmt::format("{}.nodes: unknown node set '{}' (the mesh has: {})", path, set, known));
      }
      if (s->second.empty())
        throw InputError(fmt::format("{}.nodes: node set '{}' has no nodes", path, set));
      ids.assign(s->second.begin(), s->second.end());
      summary_[name] = {{"nodes", set}, {"node_count", ids.size()}};
    } else {
      const Json& a = p.at("at");
      const double x[3] = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
      // the nearest node; of nodes at the same distance, the lowest id
      long long best = -1;
      double d2 = 0;
      for (int i = 0; i < N; ++i) {
        double r2 = 0;
        for (int d = 0; d < 3; ++d) r2 += std::pow(mesh.x0[3 * size_t(i) + d] - x[d], 2);
        if (best < 0 || r2 < d2) best = i, d2 = r2;
      }
      if (best < 0) throw InputError(fmt::format("{}.at: the mesh has no nodes", path));
      ids.push_back(best);
      summary_[name] = {{"at", a}, {"node", best}, {"distance", std::sqrt(d2)}};
    }
    for (long long g : ids) {
      probe_.push_back(k);
      gid_.push_back(g);
      local_.push_back(local_of[g]);
    }
    node_count_.push_back(static_cast<int>(ids.size()));
  }
  pair_begin_.assign(gid_.size() + 1, 0);
  values_.assign(kValues * gid_.size(), 0.0);
}

void Probes::attach(const std::vector<ContactPair*>& pairs) {
  pairs_ = pairs;
  pair_of_.clear();
  slave_of_.clear();
  // slave index of each owned local node, per pair (setup only)
  int n_local = 0;
  for (int i : local_) n_local = std::max(n_local, i + 1);
  std::vector<std::vector<int>> slave(pairs.size());
  for (size_t q = 0; q < pairs.size(); ++q) {
    slave[q].assign(n_local, -1);
    const auto& nodes = pairs[q]->slave_nodes();
    for (int s = 0; s < pairs[q]->num_slave(); ++s)
      if (pairs[q]->owned(s) && nodes[s] < n_local) slave[q][nodes[s]] = s;
  }
  for (size_t k = 0; k < gid_.size(); ++k) {
    pair_begin_[k] = static_cast<int>(pair_of_.size());
    if (local_[k] >= 0)
      for (size_t q = 0; q < pairs.size(); ++q)
        if (slave[q][local_[k]] >= 0) {
          pair_of_.push_back(static_cast<int>(q));
          slave_of_.push_back(slave[q][local_[k]]);
        }
  }
  pair_begin_[gid_.size()] = static_cast<int>(pair_of_.size());
}

const std::vector<double>& Probes::sample(const NodalFields& nf, double w_prev,
                                          const double* T_node, NodeExchange& ex) {
  std::fill(values_.begin(), values_.end(), 0.0);
  for (size_t k = 0; k < gid_.size(); ++k) {
    const int i = local_[k];
    if (i < 0) continue;
    double* out = &values_[kValues * k];
    for (int d = 0; d < 3; ++d) {
      const double vp = nf.v_prev[3 * size_t(i) + d], vn = nf.v[3 * size_t(i) + d];
      out[d] = nf.u[3 * size_t(i) + d];
      out[3 + d] = vp + w_prev * (vn - vp);
    }
    // a node in several pairs: the pair where it carries the largest normal force (as frames)
    double best = -1;
    for (int e = pair_begin_[k]; e < pair_begin_[k + 1]; ++e) {
      const ContactPair& cp = *pairs_[pair_of_[e]];
      const int s = slave_of_[e];
      if (cp.normal_force()[s] > best) {
        best = cp.normal_force()[s];
        // the pressure of the scene's area method (contact.area)
        const bool pcam = &cp.area() == &cp.area_pcam();
        out[6] = (pcam ? cp.pressure_pcam() : cp.pressure_nodal())[s];
        out[7] = cp.slip_rate()[s];
      }
    }
    out[8] = T_node ? T_node[i] : T_default_;
    // -0.0 written as 0, as the sum over ranks gives it
    for (int c = 0; c < kValues; ++c) out[c] += 0.0;
  }
  // each node is owned by one rank: the others add zeros, so the sum is exact
  ex.sum(values_.data(), static_cast<int>(values_.size()));
  return values_;
}

int Probes::value_index(const std::string& name) {
  const auto& c = columns();
  const auto it = std::find(c.begin() + (c.size() - kValues), c.end(), name);
  return it == c.end() ? -1 : static_cast<int>(it - c.end()) + kValues;
}

std::string Probes::value_names() {
  const auto& c = columns();
  std::string text;
  for (size_t i = c.size() - kValues; i < c.size(); ++i) text += (text.empty() ? "" : ", ") + c[i];
  return text;
}

void Probes::means(const double* values, double* out) const {
  const size_t P = names_.size();
  std::fill(out, out + kValues * P, 0.0);
  for (size_t k = 0; k < gid_.size(); ++k)
    for (int c = 0; c < kValues; ++c) out[kValues * probe_[k] + c] += values[kValues * k + c];
  for (size_t p = 0; p < P; ++p)
    for (int c = 0; c < kValues; ++c) out[kValues * p + c] /= node_count_[p];
}

Json Probes::summary() const {
  return summary_;
}

ProbeWriter::ProbeWriter(const std::string& path, const Probes& probes, const std::string& earlier,
                         double before)
    : path_(path), probes_(probes) {
  std::vector<std::string> old_rows;
  if (!earlier.empty()) {
    std::ifstream h(earlier);
    std::string line;
    std::getline(h, line);  // header
    while (std::getline(h, line)) {
      if (line.empty()) continue;
      if (std::stod(line.substr(0, line.find(','))) < before) old_rows.push_back(line);
    }
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(
        fmt::format("{}: cannot create the probes file: {}", path, std::strerror(errno)));
  std::string text;
  for (size_t i = 0; i < Probes::columns().size(); ++i)
    text += (i ? "," : "") + Probes::columns()[i];
  text += '\n';
  for (const auto& l : old_rows) text += l + '\n';
  put(text);
}

ProbeWriter::~ProbeWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ProbeWriter::put(const std::string& text) {
  const char* p = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(fd_, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0)
      throw std::runtime_error(fmt::format("{}: cannot write: {}", path_, std::strerror(errno)));
    p += w;
    left -= static_cast<size_t>(w);
  }
}

void ProbeWriter::write(double t, const double* v) {
  buffer_.clear();
  auto out = std::back_inserter(buffer_);
  for (int k = 0; k < probes_.size(); ++k) {
    fmt::format_to(out, "{:.17g},{},{}", t, probes_.probe_name(k), probes_.node(k));
    for (int c = 0; c < Probes::kValues; ++c)
      fmt::format_to(out, ",{:.17g}", v[Probes::kValues * size_t(k) + c]);
    buffer_ += '\n';
  }
  put(buffer_);
}

}  // namespace grip

#include "app/frame_output.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

namespace grip {

namespace {
int field_index(const char* name) {
  const auto& all = frame_field_names();
  for (size_t k = 0; k < all.size(); ++k)
    if (all[k] == name) return static_cast<int>(k);
  throw std::logic_error(std::string("frame field ") + name + " is not in frame_field_names()");
}
}  // namespace

FieldSelection::FieldSelection(const std::vector<std::string>& names)
    : on_(frame_field_names().size(), 0) {
  for (const auto& n : names) on_[field_index(n.c_str())] = 1;
}

bool FieldSelection::has(const char* name) const {
  const int k = field_index(name);
  return on_.empty() || on_[k];
}

void write_frame(FieldsWriter* writer, double t, const FrameSources& src) {
  const ElementParts& block = src.block;
  const LocalMesh& lm = src.lm;
  NodeExchange& ex = src.ex;
  const FieldSelection all;
  const FieldSelection& sel = src.fields ? *src.fields : all;
  const bool contact = !src.contacts.empty();
  const int n = lm.num_local();
  const int ne = block.num_elements();
  // what this frame needs (the same on every rank: the gathers below are collective)
  static const char* const kStress[7] = {"stress",    "stress_xx", "stress_yy", "stress_zz",
                                         "stress_xy", "stress_yz", "stress_xz"};
  bool want_stress = false;
  for (const char* s : kStress) want_stress |= sel.has(s);
  const bool want_sed = sel.has("strain_energy_density");
  static const char* const kContact[13] = {"contact_status",
                                           "contact_pressure",
                                           "contact_area",
                                           "contact_pressure_nodal",
                                           "contact_area_nodal",
                                           "friction_coefficient",
                                           "slip_rate",
                                           "frictional_energy_density",
                                           "frictional_energy",
                                           "road_facing_area",
                                           "mean_contact_pressure",
                                           "mean_slip_rate",
                                           "frictional_energy_per_metre"};
  bool want_contact = false;
  for (const char* s : kContact) want_contact |= sel.has(s);
  std::vector<double> stress, sed;
  if (want_stress || want_sed) {
    // element_fields gives xx yy zz xy yz xz (6 per element, packed); kept so (gathered and
    // written from these 6: the frame's largest buffer is 6, not 9, values per element)
    stress.resize(6 * size_t(ne));
    sed.resize(ne);
    block.element_fields(src.nf.u.data(), stress.data(), sed.data());
  }
  // on one rank these are the local arrays themselves; on more, rank 0's gathered copies
  std::vector<double> bu, bv, bs, bw, bc;
  const double* U = sel.has("displacement") ? ex.gather_nodes(src.nf.u.data(), 3, bu) : nullptr;
  const double* V = sel.has("velocity") ? ex.gather_nodes(src.nf.v.data(), 3, bv) : nullptr;
  const double* S = want_stress ? ex.gather_elements(stress.data(), 6, bs) : nullptr;
  const double* W = want_sed ? ex.gather_elements(sed.data(), 1, bw) : nullptr;
  // the part of each element (its index in scene.parts), for scenes with named parts
  std::vector<double> part, bp;
  const double* P = nullptr;
  if (block.named() && sel.has("part")) {
    part.resize(ne);
    for (int e = 0; e < ne; ++e) part[e] = block.part_of_element()[e];
    P = ex.gather_elements(part.data(), 1, bp);
  }
  // contact fields on local nodes: status, p, A, p_nodal, A_nodal, mu, slip rate, energy
  // density, energy, road-facing area, the averaging window's means (gathered only when the
  // scene has contact; otherwise every frame gets one zero field)
  constexpr int kC = 13;
  const double* CF = nullptr;
  std::vector<double> cf;
  if (contact && want_contact) {
    cf.assign(kC * size_t(n), 0.0);
    std::vector<double> best(n, -1.0);  // the largest normal force of the node so far
    // a node in several pairs: its energy, and the energy-weighted road-facing area, over all
    std::vector<double> rf_energy(src.contacts.size() > 1 ? n : 0, 0.0);
    for (ContactPair* cp : src.contacts) {
      cp->compute_other_area(lm.x0.data(), src.nf.u.data(),
                             [&ex](double* a, int nc) { ex.sum_to_owned(a, nc); });
      const auto& nodes = cp->slave_nodes();
      for (int s = 0; s < cp->num_slave(); ++s) {
        if (!cp->owned(s)) continue;
        const int i = nodes[s];
        double* c = &cf[kC * size_t(i)];
        const double energy = c[8] + cp->dissipated()[s];
        if (cp->normal_force()[s] > best[i]) {
          best[i] = cp->normal_force()[s];
          c[0] = cp->status()[s];
          c[1] = cp->pressure_pcam()[s];
          c[2] = cp->area_pcam()[s];
          c[3] = cp->pressure_nodal()[s];
          c[4] = cp->area_nodal()[s];
          c[5] = cp->mu()[s];
          c[6] = cp->slip_rate()[s];
          c[7] = cp->energy_density(s);
          c[9] = cp->road_facing_area(s);
          c[10] = cp->window_pressure(s);
          c[11] = cp->window_slip_rate(s);
        }
        c[8] = energy;
        if (!rf_energy.empty()) rf_energy[i] += cp->road_facing_area(s) * cp->dissipated()[s];
        // a node in several pairs: its window energy per metre over all of them
        c[12] += cp->window_energy_per_metre(s);
      }
    }
    // several pairs: road_facing_area the energy-weighted mean of the pairs' (as one pair's is
    // over its steps), the density the node's energy over it: density x area sums to the
    // dissipation over the nodes, as with one pair
    for (size_t i = 0; i < rf_energy.size(); ++i) {
      double* c = &cf[kC * i];
      if (c[8] > 0 && rf_energy[i] > 0) {
        c[9] = rf_energy[i] / c[8];
        c[7] = c[8] / c[9];
      }
    }
    CF = ex.gather_nodes(cf.data(), kC, bc);
  }
  // surface temperature: T_node_ of the owned nodes (thermal.initial_temperature off the surface)
  std::vector<double> bt;
  const bool want_T = sel.has("surface_temperature");
  const double* TN = src.temperature && want_T ? ex.gather_nodes(src.T_node, 1, bt) : nullptr;
  if (ex.rank() == 0) {
    const int N = lm.global_nodes;
    std::vector<double> temp(want_T ? N : 0, src.T0);
    if (TN)
      for (int i = 0; i < N; ++i) temp[i] = TN[i];
    const bool have_c = contact && want_contact;
    std::vector<std::vector<double>> c(have_c ? kC : 1, std::vector<double>(N, 0.0));
    if (have_c)
      for (int i = 0; i < N; ++i)
        for (int k = 0; k < kC; ++k) c[k][i] = CF[kC * size_t(i) + k];
    auto C = [&](int k) { return c[have_c ? k : 0].data(); };
    const std::vector<FieldsWriter::Field> nodal = {
        {"displacement", 3, U},          {"velocity", 3, V},
        {"contact_status", 1, C(0)},     {"contact_pressure", 1, C(1)},
        {"contact_area", 1, C(2)},       {"contact_pressure_nodal", 1, C(3)},
        {"contact_area_nodal", 1, C(4)}, {"friction_coefficient", 1, C(5)},
        {"slip_rate", 1, C(6)},          {"surface_temperature", 1, temp.data()},
        {"frictional_energy", 1, C(8)},  {"frictional_energy_density", 1, C(7)},
        {"road_facing_area", 1, C(9)},   {"mean_contact_pressure", 1, C(10)},
        {"mean_slip_rate", 1, C(11)},    {"frictional_energy_per_metre", 1, C(12)}};
    std::vector<FieldsWriter::Field> nf, ef;
    for (const auto& f : nodal)
      if (sel.has(f.name.c_str())) nf.push_back(f);
    if (S) {
      // Written as the full 3 x 3 tensor, row-major (XDMF "Tensor", for ParaView's tensor
      // filters; its readers label the components 0..8), and as the six named scalars
      // stress_xx ... stress_xz that every reader shows by name. (A symmetric "Tensor6" is stored
      // xx xy xz yy yz zz by the XDMF convention but labelled XX YY ZZ XY YZ XZ by ParaView's
      // Xdmf3 reader: its "ZZ" would show a shear.) Both are columns of the 6 per element,
      // written without a copy: the tensor's row-major components xx xy xz yx yy yz zx zy zz.
      static const int kFull[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};
      static const char* const kName[6] = {"stress_xx", "stress_yy", "stress_zz",
                                           "stress_xy", "stress_yz", "stress_xz"};
      if (sel.has("stress")) ef.push_back({"stress", 9, S, 6, kFull});
      for (int k = 0; k < 6; ++k)
        if (sel.has(kName[k])) ef.push_back({kName[k], 1, S + k, 6});
    }
    if (W) ef.push_back({"strain_energy_density", 1, W});
    if (P) ef.push_back({"part", 1, P});
    writer->write_frame(t, nf, ef);
  }
}

}  // namespace grip

#include "app/energy_ledger.hpp"

#include <algorithm>
#include <cmath>

namespace grip {

EnergyLedger::AtStep EnergyLedger::advance(double dt_prev, double dt_next, double external_prev,
                                           double external_next, double viscous_prev,
                                           double viscous_next, double frictional,
                                           double viscoelastic) {
  FD_ += frictional;
  VD_ += viscoelastic;
  AtStep a;
  a.external_work = W_ + 0.5 * dt_prev * external_prev;
  a.viscous = D_ + 0.5 * dt_prev * viscous_prev + VD_;
  W_ += 0.5 * dt_prev * external_prev + 0.5 * dt_next * external_next;
  D_ += 0.5 * dt_prev * viscous_prev + 0.5 * dt_next * viscous_next;
  return a;
}

double EnergyLedger::error(int step, double KE, double IE, double contact, const AtStep& w) {
  const double E = KE + IE + w.viscous + FD_ + contact - w.external_work;
  if (step == 0) E0_ = E;
  scale_ = std::max({scale_, KE, IE, std::abs(w.external_work), std::abs(contact)});
  return scale_ > 0 ? std::abs(E - E0_) / scale_ : 0.0;
}

double EnergyLedger::error_of(double KE, double IE, double external_work, double frictional,
                              double viscous, double contact) {
  const double E = KE + IE + viscous + frictional + contact - external_work;
  row_scale_ = std::max({row_scale_, KE, IE, std::abs(external_work), std::abs(contact)});
  return row_scale_ > 0 ? std::abs(E - E0_) / row_scale_ : 0.0;
}

void EnergyLedger::save(std::vector<double>& buf) const {
  buf.insert(buf.end(), {W_, D_, FD_, E0_, VD_, scale_, row_scale_});
}

void EnergyLedger::load(const std::vector<double>& b) {
  W_ = b.at(0), D_ = b.at(1), FD_ = b.at(2), E0_ = b.at(3);
  VD_ = b.at(4);
  scale_ = b.at(5);
  row_scale_ = b.at(6);
}

}  // namespace grip

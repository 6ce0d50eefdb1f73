#pragma once
// The energy bookkeeping of the explicit step (Belytschko, Liu & Moran 2000, section 6.2.3):
// external work (ALLWK), viscous dissipation (ALLVD) by the trapezoidal rule on the powers at
// the half steps plus the viscoelastic (Prony) dissipation as it happened (ALLCD), frictional
// dissipation (ALLFD) as it happened, and the balance error
//   E_total = KE + IE + ALLVD + ALLFD + contact - ALLWK,
//   energy_error = |E_total(t) - E_total(0)| / (the largest of KE, IE, |ALLWK|, |contact| so
//   far in the run: Abaqus' measure, the error against the largest energy the model has held).
#include <vector>

namespace grip {

class EnergyLedger {
 public:
  /// The works at t(n), from the accumulated sums and the first half of this step.
  struct AtStep {
    double external_work = 0, viscous = 0;
  };
  /// One step: external and viscous powers (summed over ranks) with v(n-1/2) and v(n+1/2),
  /// and the frictional and viscoelastic energies dissipated in the step just ended. Returns
  /// the works at t(n) (viscous: with the viscoelastic part) and accumulates them to
  /// t(n+1/2) + the second half.
  AtStep advance(double dt_prev, double dt_next, double external_prev, double external_next,
                 double viscous_prev, double viscous_next, double frictional,
                 double viscoelastic = 0.0);
  /// Balance error at t(n) (the first call sets E_total(0)).
  double error(int step, double KE, double IE, double contact, const AtStep& w);
  /// The balance error of given energies (an interpolated history row), with E_total(0) of
  /// the run: the same expression as error(), its scale over the interpolated rows so far.
  double error_of(double KE, double IE, double external_work, double frictional, double viscous,
                  double contact);
  double frictional() const { return FD_; }
  /// the viscoelastic part of the viscous dissipation
  double viscoelastic() const { return VD_; }
  /// Checkpoint (in this order): W, D, FD, E0, VD, the energy scales of error() and error_of().
  void save(std::vector<double>& buf) const;
  void load(const std::vector<double>& b);

 private:
  double W_ = 0, D_ = 0, FD_ = 0, E0_ = 0, VD_ = 0;
  double scale_ = 0;      ///< the largest of KE, IE, |ALLWK|, |contact| at the rows so far
  double row_scale_ = 0;  ///< the same over the interpolated rows (error_of)
};

}  // namespace grip

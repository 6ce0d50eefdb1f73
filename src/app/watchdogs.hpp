#pragma once
// The watchdogs of a run (scene.watchdog): the limits, and the one line a stop prints (exit 3).
// Each check returns that line, or "" when the run may go on; the loop calls them where the
// quantity is known and stops with the line (docs/theory.md section 5c).
#include <string>

#include "input/json_tree.hpp"

namespace grip {

class Watchdogs {
 public:
  explicit Watchdogs(const Json& watchdog);

  /// the sum of |v| over the nodes (a NaN or an overflow anywhere makes it non-finite)
  std::string velocity(double abs_sum, int step, double t, double dt) const;
  /// an element with J <= 0 (global id), or -1
  std::string inversion(long long element, double J, int step, double t) const;
  /// the largest penetration / face length over the contact nodes, and its node
  std::string penetration(double worst, long long node, int step, double t) const;
  bool penetration_exceeded(double worst) const { return worst > penetration_; }
  /// nodes clamped at the WLF pole in the step
  /// the step's clamped friction lookups (over all ranks) against wlf_clamps / table_clamps
  std::string clamps(double wlf, double table, int step, double t) const;
  /// the hottest surface node, and the count of non-finite temperatures
  std::string temperature(double max_T, double non_finite, int step, double t) const;
  /// the stable step (before the safety factor) against min_dt_ratio of the first one's;
  /// true when the run must stop (then time_step() gives the line)
  bool time_step_collapsed(double dt_stable, double dt_first) const {
    return min_dt_ratio_ > 0 && dt_stable < min_dt_ratio_ * dt_first;
  }
  /// the element with the smallest step: global id, its step, centre x, J of its centre
  struct StepSetter {
    long long element = -1;
    double element_dt = 0, centre[3] = {0, 0, 0}, J = 0;
  };
  std::string time_step(double dt_stable, double dt_first, const StepSetter& by, int step,
                        double t) const;
  /// the energy balance error (counted from step `from` on)
  std::string energy(double error, int step, int from, double t) const;

 private:
  double energy_ = 0, penetration_ = 0, wlf_clamps_ = 0, table_clamps_ = 0, max_temperature_ = 0,
         min_dt_ratio_ = 0;
};

}  // namespace grip

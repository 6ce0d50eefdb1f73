#include "app/watchdogs.hpp"

#include <cmath>

#include "fmt/format.h"

namespace grip {

Watchdogs::Watchdogs(const Json& w)
    : energy_(w.at("energy_error")),
      penetration_(w.at("penetration")),
      wlf_clamps_(w.at("wlf_clamps").get<double>()),
      table_clamps_(w.at("table_clamps").get<double>()),
      max_temperature_(w.at("max_temperature")),
      min_dt_ratio_(w.at("min_dt_ratio")) {}

std::string Watchdogs::time_step(double dt_stable, double dt_first, const StepSetter& by, int step,
                                 double t) const {
  const std::string what = fmt::format(
      "element {} has the smallest step ({:.3g} s), centred at ({:.4g}, {:.4g}, {:.4g}) m with "
      "J = {:.3g} at its centre ({}): check the loads, the supports and the material",
      by.element, by.element_dt, by.centre[0], by.centre[1], by.centre[2], by.J,
      by.J < 0.2 ? "crushed"
      : by.J > 5 ? "stretched"
                 : "distorted");
  return fmt::format(
      "the stable time step fell to {:.3g} s, {:.2g} of the first step's {:.3g} s "
      "(scene.watchdog.min_dt_ratio = {:.3g}), at step {}, t = {:.6g} s; {}",
      dt_stable, dt_stable / dt_first, dt_first, min_dt_ratio_, step, t, what);
}

std::string Watchdogs::velocity(double abs_sum, int step, double t, double dt) const {
  if (std::isfinite(abs_sum)) return "";
  return fmt::format("velocity is not finite at step {}, t = {:.6g} s (dt = {:.3g} s)", step, t,
                     dt);
}

std::string Watchdogs::inversion(long long element, double J, int step, double t) const {
  if (element < 0) return "";
  return fmt::format("element {} inverted (J = {:.3g}) at step {}, t = {:.6g} s", element, J, step,
                     t);
}

std::string Watchdogs::penetration(double worst, long long node, int step, double t) const {
  if (!(worst > penetration_)) return "";
  // at step 0 nothing has moved yet: the body starts inside the master, no penalty would help
  const char* hint =
      step == 0 ? "the body starts inside the master: check the rigid surface's point, normal or "
                  "radius, and that the mesh lies on its outer side"
                : "raise scene.contact.penalty_scale";
  return fmt::format(
      "node {} penetrates the master by {:.3g} of its face length, above "
      "scene.watchdog.penetration = {:.3g}, at step {}, t = {:.6g} s ({})",
      node, worst, penetration_, step, t, hint);
}

std::string Watchdogs::clamps(double wlf, double table, int step, double t) const {
  if (wlf > wlf_clamps_)
    return fmt::format(
        "{:.0f} contact nodes had T - T_ref within 1 % of C2 of the WLF pole -C2 (or below it) "
        "in one step, above scene.watchdog.wlf_clamps = {:.0f}, at step {}, t = {:.6g} s",
        wlf, wlf_clamps_, step, t);
  if (table > table_clamps_)
    return fmt::format(
        "{:.0f} contact nodes looked up the friction table outside its slip rates or "
        "temperatures in one step, above scene.watchdog.table_clamps = {:.0f}, at step {}, "
        "t = {:.6g} s",
        table, table_clamps_, step, t);
  return "";
}

std::string Watchdogs::temperature(double max_T, double non_finite, int step, double t) const {
  if (non_finite > 0)
    return fmt::format(
        "surface temperature is not finite at {:.0f} node(s) at step {}, t = "
        "{:.6g} s",
        non_finite, step, t);
  if (!(max_T > max_temperature_)) return "";
  return fmt::format(
      "surface temperature {:.1f} K above scene.watchdog.max_temperature = "
      "{:.1f} K at step {}, t = {:.6g} s",
      max_T, max_temperature_, step, t);
}

std::string Watchdogs::energy(double error, int step, int from, double t) const {
  if (step < from || !(error > energy_)) return "";
  return fmt::format(
      "energy balance error {:.3g} above scene.watchdog.energy_error = {:.3g} "
      "at step {}, t = {:.6g} s",
      error, energy_, step, t);
}

}  // namespace grip

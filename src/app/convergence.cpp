#include "app/convergence.hpp"

#include <algorithm>
#include <cmath>

#include "fmt/format.h"

namespace grip {

const char* verdict_name(Convergence::Verdict v) {
  switch (v) {
    case Convergence::Verdict::converged:
      return "yes";
    case Convergence::Verdict::not_converged:
      return "no";
    default:
      return "unknown";
  }
}

Convergence assess_convergence(const std::vector<double>& q, double limit, double order,
                               double ratio, double uncertainty) {
  Convergence c;
  const size_t n = q.size();
  c.observed_order.assign(n, NAN);
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(q[i])) {
      c.verdict = Convergence::Verdict::not_converged;
      c.reason = fmt::format("run {} of the series has no value", i);
      return c;
    }
  const bool known = std::isfinite(limit);
  // s: the errors against the limit, or the successive differences; s[j] belongs to run at[j]
  // for the observed order (the finer run of an error pair, the middle run of a triple)
  double scale = known ? std::abs(limit) : 0.0;
  for (double v : q) scale = std::max(scale, std::abs(v));
  const double zero =
      std::max(1e-12 * scale, known && uncertainty > 0 ? uncertainty * std::abs(limit) : 0.0);
  std::vector<double> s;
  if (known)
    for (double v : q) s.push_back(std::abs(v - limit));
  else
    for (size_t i = 0; i + 1 < n; ++i) s.push_back(std::abs(q[i + 1] - q[i]));
  for (double& v : s)
    if (v <= zero) v = 0.0;
  const char* what = known ? "errors against the limit" : "successive differences";
  if (s.size() < 2) {
    c.reason = fmt::format("{} run(s) give {} of the {}; judging convergence needs two", n,
                           s.size(), what);
    return c;
  }
  const bool with_order = std::isfinite(order) && order > 0 && std::isfinite(ratio) && ratio > 1;
  // run index of the observed order from s[j-1], s[j]: j with errors (run j), j with
  // differences (the middle run of q[j-1], q[j], q[j+1])
  for (size_t j = 1; j < s.size(); ++j)
    if (with_order && s[j - 1] > 0 && s[j] > 0)
      c.observed_order[j] = std::log(s[j - 1] / s[j]) / std::log(ratio);
  for (size_t j = 1; j < s.size(); ++j) {
    if (s[j] == 0 && s[j - 1] == 0) continue;
    if (!(s[j] < s[j - 1])) {
      c.verdict = Convergence::Verdict::not_converged;
      c.reason = known ? fmt::format(
                             "the error does not shrink from run {} to run {} ({:.3g} "
                             "then {:.3g})",
                             j - 1, j, s[j - 1], s[j])
                       : fmt::format(
                             "the successive differences do not shrink at run {} "
                             "(|q{}-q{}| = {:.3g}, then |q{}-q{}| = {:.3g})",
                             j, j, j - 1, s[j - 1], j + 1, j, s[j]);
      return c;
    }
  }
  c.verdict = Convergence::Verdict::converged;
  c.reason = fmt::format("the {} shrink over the series", what);
  if (known && uncertainty > 0)
    for (size_t j = 0; j < s.size(); ++j)
      if (s[j] == 0) {
        c.reason += fmt::format(" (within the reference's uncertainty {:.3g} from run {} on)",
                                uncertainty, j);
        break;
      }
  if (with_order) {
    size_t last = n;
    for (size_t i = 0; i < n; ++i)
      if (std::isfinite(c.observed_order[i])) last = i;
    if (last == n) {
      c.reason += "; no observed order (the finest values agree to round-off)";
      return c;
    }
    const double p = c.observed_order[last];
    if (p < 0.5 * order || p > 2.0 * order) {
      c.verdict = Convergence::Verdict::not_converged;
      c.reason = fmt::format(
          "observed order {:.3g} at run {}, outside [{:.3g}, {:.3g}] (assumed "
          "order {:.3g}, ratio {:.3g})",
          p, last, 0.5 * order, 2.0 * order, order, ratio);
      return c;
    }
    c.reason += fmt::format("; observed order {:.3g} at run {}, within [{:.3g}, {:.3g}]", p, last,
                            0.5 * order, 2.0 * order);
  }
  return c;
}

}  // namespace grip

#pragma once
// Is a refinement series converging? The judgement `grip study` makes before it reports errors
// against a reference taken from its own runs (docs/studies.md, "Convergence").
//
// The series q_0 ... q_{n-1} runs from coarse to fine. Without a known limit it is judged on
// the successive differences d_i = |q_{i+1} - q_i|; with one (an analytic reference) on the
// errors e_i = |q_i - limit|. Call that sequence s. The series is converged when
//   1. s shrinks over the whole series: s_{j+1} < s_j for every j (two zeros in a row pass:
//      the quantity no longer changes; values below 1e-12 |q| are round-off and count as 0), and
//   2. where an order p and a ratio r are given, the observed order of the finest triple (pair,
//      with a known limit) lies in [p/2, 2p]:
//        differences: p_obs(i) = log(d_{i-1} / d_i) / log r, at the middle run i = 1 ... n-2;
//        errors:      p_obs(i) = log(e_{i-1} / e_i) / log r, at run i = 1 ... n-1.
// With a known limit of stated relative uncertainty u, errors at or below u |limit| count as 0
// too: a run within the reference's uncertainty has no observed order, and the finest order
// above it decides.
// The coarser observed orders are reported but do not decide (a coarse run may lie before the
// asymptotic range). A series with fewer than two entries of s (three runs, two with a known
// limit) cannot be judged; a run without a value (it failed) makes its series not converged.
#include <string>
#include <vector>

namespace grip {

struct Convergence {
  enum class Verdict { converged, not_converged, undetermined };
  Verdict verdict = Verdict::undetermined;
  /// per run of the series; NaN where it is not defined (see above)
  std::vector<double> observed_order;
  /// one sentence: why the verdict (the first failing rule, or what was checked)
  std::string reason;
};

/// The verdict on q (coarse to fine). limit: the exact value, NaN when unknown. order, ratio:
/// the assumed order of convergence and the refinement ratio between successive runs; NaN (or
/// ratio <= 1) when not given: then no observed order and no order check. uncertainty: with a
/// known limit, its relative uncertainty (a reference extrapolated or measured, not exact):
/// errors at or below uncertainty |limit| are within it and count as zero, as round-off does.
Convergence assess_convergence(const std::vector<double>& q, double limit, double order,
                               double ratio, double uncertainty = 0.0);

/// "yes", "no" or "unknown"
const char* verdict_name(Convergence::Verdict v);

}  // namespace grip

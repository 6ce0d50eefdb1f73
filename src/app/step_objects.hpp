#pragma once
// The kinds of things a time step holds, each behind a small interface that the loop calls at
// its place in the step (simulation.cpp has the step order):
//
//   forces at t(n)     Load::add_forces            (f_ext, follower pressure, ...)
//   velocities         Constraint::impose          (prescribed motions and rigid bodies take
//                                                   v(n+1/2) of their nodes; reactions at t(n))
//   positions          Constraint::advance         (after u(n+1) = u(n) + dt v(n+1/2))
//   history            columns() / values()        (named columns, collective values)
//   checkpoint         save() / load()             (the state that carries between steps)
//
// Each kind lives in its own file and is built from its YAML block in one place
// (build_constraints, build_loads); the loop knows none of their classes.
#include <string>
#include <vector>

#include "parallel/exchange.hpp"

namespace grip {

/// Nodal fields over the local (owned + ghost) nodes, [n][3] where vector valued. Owned by the
/// time loop; the step's objects get a reference.
struct NodalFields {
  int num_local = 0, num_owned = 0;
  std::vector<double> u, v, v_prev, f, mass, inv_mass;
};

/// The time levels of one step: t(n), dt(n-1/2), dt(n+1/2) and their mean (the central
/// difference step of the velocity).
struct StepTimes {
  double t = 0, dt_prev = 0, dt_next = 0, dt_avg = 0;
};

/// Power of the external forces with v(n-1/2) (prev) and v(n+1/2) (next), this rank's share:
/// the energy ledger takes the trapezoidal work from it.
struct PowerPair {
  double prev = 0, next = 0;
};

/// A kinematic constraint: a prescribed motion of node components, or a body that moves its
/// nodes as one. impose() runs after the free velocity update v(n+1/2) = v(n-1/2) + dt a(n) on
/// the owned nodes (v_prev holds v(n-1/2), f the assembled force at t(n)).
class Constraint {
 public:
  virtual ~Constraint() = default;
  const std::string& name() const { return name_; }
  /// Once, after the lumped mass is assembled (a body takes its mass from its nodes).
  virtual void setup(const NodalFields& nf, NodeExchange& ex) {}
  /// Sets v(n+1/2) of its owned nodes, computes its reaction at t(n) and adds its power.
  /// Collective (a body sums its nodes' forces over ranks).
  virtual void impose(const StepTimes& st, NodalFields& nf, NodeExchange& ex, bool root,
                      PowerPair& power) = 0;
  /// After the positions' update with step dt (a body's own displacement).
  virtual void advance(double dt) {}
  /// Its history column names, appended.
  virtual void columns(std::vector<std::string>& names) const = 0;
  /// Its history values at t(n), appended (collective: may reduce over ranks).
  virtual void values(NodeExchange& ex, std::vector<double>& row) const = 0;
  /// Adds, component by component, the kinetic energy of mass the nodes do not carry (a
  /// plate's added mass) at t(n) = v(n-1/2) + w_prev (v(n+1/2) - v(n-1/2)).
  virtual void add_kinetic_energy(double w_prev, double& KE) const {}
  /// Checkpoint: the state that carries from one step to the next.
  virtual void save(std::vector<double>& buf) const {}
  virtual void load(const std::vector<double>& buf, size_t& pos) {}

 protected:
  std::string name_;
};

/// An applied load: adds its forces at time t into f_ext (this rank's unassembled share, local
/// nodes) from the current positions x0 + u.
class Load {
 public:
  virtual ~Load() = default;
  const std::string& name() const { return name_; }
  virtual void add_forces(double t, const double* x0, const double* u, double* f_ext) const = 0;

 protected:
  std::string name_;
};

}  // namespace grip

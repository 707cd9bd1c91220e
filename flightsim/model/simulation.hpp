#pragma once
// Time marching of the flight model: RK4 at the coupling step (0.01 s) with
// optional sub-steps for the blade dynamics; controls held over a step; the
// attitude quaternion renormalised after every step.

#include "flightsim/model/aircraft.hpp"

namespace rotorship::flightsim {

class Simulation {
 public:
  Simulation(const Aircraft& model, const AirVelocityField* field, State x0, double dt, int substeps = 1);
  /// Advances one step of dt with controls u.
  void step(const StickInputs& u);
  double time() const { return m_t; }
  const State& state() const { return m_x; }
  double dt() const { return m_dt; }
  void set_field(const AirVelocityField* f) { m_field = f; }
  /// Resumes from a checkpoint (flightsim/io/sim_checkpoint.hpp): state and clock as they were.
  void restore(State x, double t) {
    m_x = std::move(x);
    m_t = t;
  }
  /// Diagnostics at the current state for controls u.
  ModelOutputs outputs(const StickInputs& u) const;
  Vec3 position() const { return m_x.segment<3>(idx::position); }
  Vec3 velocity_earth() const { return body_to_earth(m_x) * Vec3(m_x.segment<3>(idx::velocity)); }

 private:
  const Aircraft& m_model;
  const AirVelocityField* m_field;
  State m_x;
  double m_t = 0, m_dt;
  int m_sub;
};

}  // namespace rotorship::flightsim

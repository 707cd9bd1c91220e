#include "flightsim/model/simulation.hpp"

#include <stdexcept>

#include "flightsim/math/rk4.hpp"

namespace rotorship::flightsim {

Simulation::Simulation(const Aircraft& model, const AirVelocityField* field, State x0, double dt, int substeps)
    : m_model(model), m_field(field), m_x(std::move(x0)), m_dt(dt), m_sub(substeps) {
  if (!(dt > 0) || substeps < 1)
    throw std::invalid_argument("simulation: step must be > 0 and sub-steps >= 1 (got " + std::to_string(dt) + " s, " +
                                std::to_string(substeps) + ")");
}

void Simulation::step(const StickInputs& u) {
  const double h = m_dt / m_sub;
  auto f = [&](double t, const State& x) { return m_model.derivative(t, x, u, m_field); };
  for (int i = 0; i < m_sub; ++i) {
    m_x = rk4_step(f, m_t, m_x, h);
    m_t += h;
  }
  m_x.segment<4>(idx::quaternion).normalize();
  if (!m_x.allFinite())
    throw std::runtime_error("simulation: the state is no longer finite at t = " + std::to_string(m_t) + " s");
}

ModelOutputs Simulation::outputs(const StickInputs& u) const {
  ModelOutputs o;
  m_model.derivative(m_t, m_x, u, m_field, &o);
  return o;
}

}  // namespace rotorship::flightsim

#pragma once
// Two-way coupling: the flight simulation's side of the exchange messages
// (coupling/protocol/messages.hpp). SI, Earth frame; forces ON THE AIR.
//
// How double counting is avoided: the CFD's velocities at the blade segments
// already carry the rotor's own induced flow (its source terms come from these
// loads), so with a field that says includes_rotor_induced_flow() the model
// switches Pitt-Peters off for the main rotor and the rotor-wash interference
// tables off for fuselage, tails and tail rotor. The tail rotor is sent as a
// disk of thrust T; the velocity the CFD returns at its hub carries that disk's
// induced flow, so the model adds back lambda_TR Omega_TR R_TR along the thrust
// axis (removing the flow its own Bailey inflow state already represents) and
// keeps its Bailey inflow.

#include <vector>

#include "coupling/protocol/messages.hpp"
#include "flightsim/model/aircraft.hpp"

namespace rotorship::flightsim {

/// Loads for step `step` at state x (controls u); the sample points are those
/// of the state one step `dt` ahead (rotor turned by Omega dt, aircraft moved by v dt),
/// where the CFD's velocities will be used. The rotors come from
/// Aircraft::rotor_loads; this converts them to the protocol's message.
protocol::LoadsMessage make_loads_message(const Aircraft& aircraft, const State& x, const StickInputs& u,
                                          const AirVelocityField* field, double time, std::int64_t step, double dt);

/// Converts the CFD's answer for the field of the next step.
std::vector<Vec3> to_vectors(const protocol::VelocitiesMessage& v);

}  // namespace rotorship::flightsim

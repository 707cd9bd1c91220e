#pragma once
// The ship of a ship-airwake case, and the wind over its deck.
//
//   ship.heading          angle: where the bow points, clockwise from North
//   ship.wind_over_deck   angle, signed: where the relative wind comes from,
//                         clockwise from the bow (+30 deg: from 30 deg off the
//                         starboard bow, "Green 30"; -30 deg: off the port bow,
//                         "Red 30")
//
// With a ship section the wind's direction follows from these two,
//   wind from (true) = ship.heading + ship.wind_over_deck,
// and wind.from_direction must be left out; wind.speed is then the speed of
// the wind over the deck (the ship is at rest in the CFD's frame: the
// relative wind is what an inviscid, steady-ship airwake sees).

#include "case_file.hpp"
#include "case_schema.hpp"

namespace rotorship::casefile {

void declare_ship_keys(Schema& schema);

/// The direction the wind blows from (rad, clockwise from North, in
/// [0, 2 pi)): from the ship section if there is one, else
/// wind.from_direction.
double wind_from_direction(const CaseFile& c);

}  // namespace rotorship::casefile

#pragma once
// The case keys of the approach trajectory (flightsim.trajectory.kind:
// approach; flightsim/pilot/approach_path.hpp):
//   flightsim.trajectory.approach.hover.{north, east, altitude}   the hover point (CG)
//   .from_bearing        direction from the hover point to the start, clockwise from North
//   .distance            horizontal, start to hover point
//   .start_height        start above the hover point
//   .deceleration_time   25 kt -> hover takes this long (V0 = 2 distance / time)
//   .letdown, .letdown_time   the sink after the hover, and how long it takes
//   .heading             held throughout
//   .waypoint_interval   sampling of the path for the pilot (default 0.1 s)
// The flight starts trimmed on the path: flightsim.initial and flightsim.trim
// must be the path's start, its speed and track (checked, with the values
// they must have).

#include <vector>

#include "coupling/case/case_file.hpp"
#include "coupling/case/case_schema.hpp"
#include "flightsim/pilot/approach_path.hpp"

namespace rotorship::flightsim {

void declare_approach_keys(casefile::Schema& schema);

/// The approach of a case whose trajectory kind is approach.
ApproachPath approach_from_case(const casefile::CaseFile& c);

/// Throws casefile::CaseError naming each of flightsim.initial.* and
/// flightsim.trim.* that is not the path's start (position within 0.3 m,
/// heading and track within 0.1 deg, speed within 0.05 kt), with its value.
void check_approach_start(const casefile::CaseFile& c, const ApproachPath& path, const Vec3& initial_position,
                          double initial_heading, double ground_speed, double track);

}  // namespace rotorship::flightsim

#pragma once
// Participant options from a validated case file (the coupling.* keys:
// coupling.peer_timeout, coupling.step, coupling.startup_timeout,
// coupling.shared_group); case_hash.hpp gives the hash the
// launcher puts in `session` so that both programs prove they read the same case.
// Library rotorship_protocol_case (built where rotorship_case exists).

#include <cstdint>
#include <filesystem>
#include <string>

#include "coupling/case/case_file.hpp"
#include "coupling/protocol/case_hash.hpp"
#include "coupling/protocol/participant.hpp"

namespace rotorship::protocol {

/// peer_timeout, coupling_step, startup_timeout and shared_group from the case (SI already), the
/// start-up clock started at this program's start, restart_step as given.
ParticipantOptions participant_options_from_case(const casefile::CaseFile& case_file, std::int64_t restart_step = 0);


}  // namespace rotorship::protocol

#pragma once
// A side that fails before it joins the exchange (a case error, a bad mesh,
// a trim that does not converge) has no Participant and so no exit guard;
// without a word from it, its peer would wait its whole startup_timeout for a
// hello that never comes. This tells the peer at once (coupling/PROTOCOL.md,
// "Failing before joining"): the peer's wait for hello.<side> also watches
// exit.<side> and stops with this reason.

#include <filesystem>
#include <string>

#include "coupling/protocol/side.hpp"

namespace rotorship::protocol {

/// Writes exit.<side> (status error, no step, `reason`) into `exchange_dir`
/// for the run its `session` names, if the session exists and reads as a
/// valid session in a directory that passes the owner-only "Who may write
/// here" check, and this side has neither joined (hello.<side>) nor exited
/// (exit.<side>) there: a failure before the session exists, or after a
/// Participant took over, writes nothing (the refusals of a joining side stay
/// file-free). Created exclusively, never replacing a file. Never throws;
/// returns whether it wrote the file.
/// Call it only on a way out taken before the Participant was constructed.
bool report_exit_before_joining(Side side, const std::filesystem::path& exchange_dir, const std::string& reason);

}  // namespace rotorship::protocol

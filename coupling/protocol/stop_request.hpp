#pragma once
// A graceful stop on SIGTERM, SIGINT or SIGHUP (a batch scheduler's time
// limit, scancel, Ctrl-C): the first such signal only records itself, and the
// program stops at its next safe point with a checkpoint of the last coupling
// step it can resume from (two-way runs: cfd/coupled/two_way_run.hpp,
// flightsim/app/main.cpp); a second one ends the process at once (the
// signal's default action). Install before the Participant, so that its exit
// guard (exit_guard.hpp) still writes exit.<side> at the first signal, telling
// the peer at once, and then hands the signal on to this handler.

namespace rotorship::protocol {

/// Installs the handler for SIGTERM, SIGINT and SIGHUP (not for a signal the
/// parent set to be ignored).
void install_stop_request_handlers();

/// The signal that asked for a stop, or 0.
int stop_requested();

/// "SIGTERM", "SIGINT", "SIGHUP" or "signal N".
const char* signal_text(int sig);

}  // namespace rotorship::protocol

// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map run: the signals that stop an optimization after its current step (SIGINT, SIGTERM,
// SIGHUP) and whether progress lines go to a terminal.
#ifndef CIT_MAP_STOP_SIGNALS_H
#define CIT_MAP_STOP_SIGNALS_H

#include <csignal>

namespace cit_map {

// The number of the first stop signal received, 0 if none: the optimizer's callback reads it
// after every step, and no further pair of a --demo run is started once it is set.
extern volatile std::sig_atomic_t interrupted;

// Installs the handler of the stop signals. The first one sets `interrupted`; the handler then
// restores the default actions, so that a second signal ends the program at once.
void install_stop_signal_handlers();

// "SIGINT", "SIGTERM", "SIGHUP" or "a signal"
const char* signal_name(int signal_number);

bool stderr_is_terminal();

} // namespace cit_map

#endif // CIT_MAP_STOP_SIGNALS_H

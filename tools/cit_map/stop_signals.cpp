// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map run: the handler of the stop signals (see stop_signals.h).

#include "stop_signals.h"

#include <cstdio>

#ifdef _WIN32
#include <io.h>
#else
#include <unistd.h>
#endif

namespace cit_map {

namespace {

// The signals that ask a run to stop: Ctrl-C (SIGINT), SIGTERM (sent by `timeout`, `kill` and
// batch schedulers such as Slurm at a time limit) and SIGHUP (a closed terminal or ssh session).
#ifdef SIGHUP
const int stop_signals[] = {SIGINT, SIGTERM, SIGHUP};
#else
const int stop_signals[] = {SIGINT, SIGTERM};
#endif

extern "C" void on_stop_signal(int signal_number) {
  interrupted = signal_number;
  for(int s : stop_signals)
    std::signal(s, SIG_DFL);
}

} // namespace

volatile std::sig_atomic_t interrupted = 0;

void install_stop_signal_handlers() {
  for(int s : stop_signals)
    std::signal(s, on_stop_signal);
}

const char* signal_name(int signal_number) {
  switch(signal_number) {
  case SIGINT:
    return "SIGINT";
  case SIGTERM:
    return "SIGTERM";
#ifdef SIGHUP
  case SIGHUP:
    return "SIGHUP";
#endif
  }
  return "a signal";
}

bool stderr_is_terminal() {
#ifdef _WIN32
  return _isatty(_fileno(stderr)) != 0;
#else
  return isatty(fileno(stderr)) != 0;
#endif
}

} // namespace cit_map

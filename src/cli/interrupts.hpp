// How the CLI ends when it is interrupted (SIGINT, SIGTERM, SIGHUP): the
// temporaries of outputs being written are removed, a line on stderr says
// so, and the process dies of the signal (status 128 + signal in a shell),
// as a caller expects of an interrupted program.
#pragma once

namespace swarmprop::cli {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (each unless it was
// ignored when the program started: nohup and background jobs keep theirs),
// and ignores SIGXFSZ, so that a file-size limit (ulimit -f) makes write()
// fail with EFBIG, reported like any failed write, instead of killing the
// process with its temporary left behind.
void install_interrupt_handlers() noexcept;

// Whether the handler has started; the interrupted run then must not exit on
// its own (a failure it meets is the handler's doing), only wait for the end.
bool interrupt_in_progress() noexcept;

// Waits for the handler (in another thread) to end the process.
[[noreturn]] void await_interrupt_end() noexcept;

}  // namespace swarmprop::cli

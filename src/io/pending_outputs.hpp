// The registry of output temporaries being written (internal to the I/O code).
//
// atomic_file creates, renames and removes its temporary through these
// functions, so that remove_unfinished_outputs() (swarmprop/io.hpp), called
// from a signal handler, finds every temporary that exists at that moment and
// can unlink it. The registry is a fixed array of path buffers with an atomic
// state each: no allocation, no lock, nothing a handler cannot touch. Each
// function blocks all signals in its own thread while a slot is in a
// transitional state, so that a handler never interrupts the thread it would
// have to wait for.
//
// Exported (SWARMPROP_API) although internal: the CLI links its own copy of
// atomic_file (for the study, which is not in the library), and both copies
// must share the library's one registry.
#pragma once

#include <sys/types.h>

#include "swarmprop/export.hpp"

namespace swarmprop::detail {

// Temporaries tracked at once; a writer beyond them works untracked (no
// clean-up on a signal), which only a program with that many concurrent
// writers can meet.
inline constexpr int pending_output_slots = 64;

// open(path, flags | O_CREAT, mode) and, when it succeeds, registers `path`;
// *slot is its slot or -1 (untracked: registry full or path too long).
// Returns the descriptor or -1 with errno set (ECANCELED once
// remove_unfinished_outputs() has run: nothing may be created after it).
SWARMPROP_API int create_pending_output(const char* path, int flags, mode_t mode, int* slot) noexcept;

// rename(temp, target) and release of the slot. Returns 0, or -1 with errno
// set (ECANCELED: the temporary was removed by remove_unfinished_outputs()),
// in which case the slot stays registered for discard_pending_output().
SWARMPROP_API int commit_pending_output(int slot, const char* temp, const char* target) noexcept;

// unlink(temp) and release of the slot, for a write given up; a temporary
// already removed by remove_unfinished_outputs() is left to it.
SWARMPROP_API void discard_pending_output(int slot, const char* temp) noexcept;

}  // namespace swarmprop::detail

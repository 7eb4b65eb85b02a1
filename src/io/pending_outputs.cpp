#include "io/pending_outputs.hpp"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "swarmprop/io.hpp"

namespace swarmprop {

namespace detail {

namespace {

// A slot's life: free -> busy (its owner creates the file) -> pending (the
// file exists, its owner writes it) -> busy (rename or unlink) -> free. A
// handler turns pending into removed (for good). Busy lasts one system call,
// with every signal blocked in the owner's thread, so a handler (which then
// runs in another thread) may wait for it to end.
enum slot_state : int { slot_free, slot_busy, slot_pending, slot_removed };

struct slot {
    std::atomic<int> state{slot_free};
    char path[PATH_MAX];  // PATH_MAX: open() refuses longer paths anyway
};

static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only use lock-free atomics");
static_assert(std::atomic<std::size_t>::is_always_lock_free);

slot g_slots[pending_output_slots];
// Set by remove_unfinished_outputs(): no slot may become pending after it.
std::atomic<bool> g_closed{false};
std::atomic<std::size_t> g_committed{0};

// Blocks every signal in this thread for its lifetime.
class signals_blocked {
public:
    signals_blocked() noexcept {
        sigset_t all;
        sigfillset(&all);
        pthread_sigmask(SIG_SETMASK, &all, &m_saved);
    }
    signals_blocked(const signals_blocked&) = delete;
    signals_blocked& operator=(const signals_blocked&) = delete;
    ~signals_blocked() { pthread_sigmask(SIG_SETMASK, &m_saved, nullptr); }

private:
    sigset_t m_saved{};
};

constexpr int no_slot = -1;      // registry full: the file is untracked
constexpr int closed_slot = -2;  // remove_unfinished_outputs() has run

// The slot made busy for its owner, or no_slot, or closed_slot.
int claim_slot() noexcept {
    for (int i = 0; i < pending_output_slots; ++i) {
        int expected = slot_free;
        if (!g_slots[i].state.compare_exchange_strong(expected, slot_busy)) continue;
        // Checked after the claim (both sequentially consistent): either this
        // sees g_closed, or the handler, which sets it before it scans, sees
        // the slot busy and waits for it.
        if (g_closed.load()) {
            g_slots[i].state.store(slot_free);
            return closed_slot;
        }
        return i;
    }
    return g_closed.load() ? closed_slot : no_slot;
}

}  // namespace

int create_pending_output(const char* path, int flags, mode_t mode, int* slot_index) noexcept {
    *slot_index = no_slot;
    const std::size_t length = std::strlen(path);
    const signals_blocked blocked;
    // A longer path is refused by open() itself.
    const int index = length < PATH_MAX ? claim_slot() : no_slot;
    if (index == closed_slot) {
        errno = ECANCELED;
        return -1;
    }
    if (index == no_slot) return ::open(path, flags | O_CREAT, mode);
    slot& s = g_slots[index];
    std::memcpy(s.path, path, length + 1);
    const int fd = ::open(path, flags | O_CREAT, mode);
    if (fd < 0) {
        const int error = errno;
        s.state.store(slot_free);
        errno = error;
        return -1;
    }
    s.state.store(slot_pending);
    *slot_index = index;
    return fd;
}

int commit_pending_output(int slot_index, const char* temp, const char* target) noexcept {
    if (slot_index < 0) return ::rename(temp, target);
    slot& s = g_slots[slot_index];
    const signals_blocked blocked;
    int expected = slot_pending;
    if (!s.state.compare_exchange_strong(expected, slot_busy)) {
        errno = ECANCELED;  // removed by remove_unfinished_outputs()
        return -1;
    }
    if (::rename(temp, target) != 0) {
        const int error = errno;
        s.state.store(slot_pending);
        errno = error;
        return -1;
    }
    // Counted before the slot is released: a handler that finds the slot
    // free also finds the count.
    g_committed.fetch_add(1);
    s.state.store(slot_free);
    return 0;
}

void discard_pending_output(int slot_index, const char* temp) noexcept {
    if (slot_index < 0) {
        (void)::unlink(temp);
        return;
    }
    slot& s = g_slots[slot_index];
    const signals_blocked blocked;
    int expected = slot_pending;
    if (!s.state.compare_exchange_strong(expected, slot_busy)) return;  // the handler removed it
    (void)::unlink(temp);
    s.state.store(slot_free);
}

}  // namespace detail

unfinished_outputs remove_unfinished_outputs() noexcept {
    using namespace detail;
    g_closed.store(true);
    unfinished_outputs result;
    for (slot& s : g_slots) {
        while (true) {
            int state = s.state.load();
            if (state == slot_busy) continue;  // another thread's system call, signals blocked there
            if (state != slot_pending) break;
            if (s.state.compare_exchange_strong(state, slot_removed)) {
                if (::unlink(s.path) == 0) ++result.removed;
                break;
            }
        }
    }
    result.committed = g_committed.load();
    return result;
}

}  // namespace swarmprop

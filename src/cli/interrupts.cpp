#include "cli/interrupts.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstring>

#include "swarmprop/io.hpp"

namespace swarmprop::cli {

namespace {

constexpr int handled_signals[] = {SIGINT, SIGTERM, SIGHUP};

static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only use lock-free atomics");
std::atomic<bool> g_interrupted{false};

// A message assembled without allocation or stdio (neither is
// async-signal-safe).
class signal_text {
public:
    void add(const char* text) noexcept {
        for (; *text != '\0' && m_size < sizeof m_text; ++text) m_text[m_size++] = *text;
    }
    void add(std::size_t number) noexcept {
        char digits[24];
        std::size_t n = 0;
        do {
            digits[n++] = char('0' + number % 10);
            number /= 10;
        } while (number != 0);
        while (n > 0 && m_size < sizeof m_text) m_text[m_size++] = digits[--n];
    }
    void write_to(int fd) const noexcept {
        std::size_t done = 0;
        while (done < m_size) {
            const ssize_t n = ::write(fd, m_text + done, m_size - done);
            if (n <= 0) return;  // nothing better to do with a broken stderr
            done += std::size_t(n);
        }
    }

private:
    char m_text[160];
    std::size_t m_size = 0;
};

const char* signal_name(int sig) noexcept {
    switch (sig) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        case SIGHUP:
            return "SIGHUP";
    }
    return "a signal";
}

extern "C" void on_interrupt(int sig) {
    // A second signal (in another thread; in this one they are blocked while
    // the handler runs) waits for the first handler's end, so that the
    // clean-up is never cut short.
    if (g_interrupted.exchange(true)) await_interrupt_end();
    const unfinished_outputs outputs = remove_unfinished_outputs();
    signal_text text;
    text.add("swarmprop: interrupted by ");
    text.add(signal_name(sig));
    if (outputs.committed == 0) {
        text.add("; no output written\n");
    } else {
        text.add(" after ");
        text.add(outputs.committed);
        text.add(outputs.committed == 1 ? " output file had been written\n"
                                        : " output files had been written\n");
    }
    text.write_to(STDERR_FILENO);
    // Die of the signal itself: the default action, unblocked (it is blocked
    // while its handler runs).
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    sigaction(sig, &default_action, nullptr);
    sigset_t only;
    sigemptyset(&only);
    sigaddset(&only, sig);
    pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
    raise(sig);
    _exit(128 + sig);  // not reached: the default action of these signals ends the process
}

}  // namespace

void install_interrupt_handlers() noexcept {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    // While one handler runs, the other handled signals wait in its thread.
    sigemptyset(&action.sa_mask);
    for (const int sig : handled_signals) sigaddset(&action.sa_mask, sig);
    for (const int sig : handled_signals) {
        struct sigaction previous {};
        if (sigaction(sig, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
        sigaction(sig, &action, nullptr);
    }
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGXFSZ, &ignore, nullptr);
}

bool interrupt_in_progress() noexcept {
    return g_interrupted.load();
}

void await_interrupt_end() noexcept {
    while (true) pause();
}

}  // namespace swarmprop::cli

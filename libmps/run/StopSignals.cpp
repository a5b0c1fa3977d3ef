#include "StopSignals.hpp"

#include <csignal>
#include <ctime>

namespace mps {

namespace {

volatile std::sig_atomic_t receivedSignal = 0;
volatile std::time_t firstReceivedAt = 0;
// `timeout` and a terminal send a signal to the solver and again to its process
// group, so a repeat within this many seconds is the same request.
constexpr std::time_t sameRequest = 2;

extern "C" void noteStop(int signal) {
    const std::time_t now = std::time(nullptr);  // async-signal-safe in POSIX
    if (!receivedSignal) {
        receivedSignal = signal;
        firstReceivedAt = now;
    } else if (now - firstReceivedAt >= sameRequest) {  // asked again: stop at once
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
}

using Handler = void (*)(int);
Handler earlierInterrupt = SIG_DFL, earlierTerminate = SIG_DFL;

}  // namespace

StopSignals::StopSignals() {
    receivedSignal = 0;
    earlierInterrupt = std::signal(SIGINT, noteStop);
    earlierTerminate = std::signal(SIGTERM, noteStop);
}

StopSignals::~StopSignals() {
    std::signal(SIGINT, earlierInterrupt == SIG_ERR ? SIG_DFL : earlierInterrupt);
    std::signal(SIGTERM, earlierTerminate == SIG_ERR ? SIG_DFL : earlierTerminate);
}

int StopSignals::received() const { return receivedSignal; }

const char* StopSignals::name(int signal) { return signal == SIGINT ? "SIGINT" : "SIGTERM"; }

}  // namespace mps

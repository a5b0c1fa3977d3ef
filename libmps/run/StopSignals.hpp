#pragma once
// A run told to stop by SIGINT or SIGTERM (Ctrl-C, `timeout`, a batch
// system's wall-time limit) ends the step it is in, writes its state and
// returns, so that `startFrom latestTime;` goes on from there and nothing
// since the last write is lost. A second signal, two seconds or more after
// the first, stops it at once, as without the handlers.

namespace mps {

class StopSignals {
  public:
    StopSignals();   // installs the handlers
    ~StopSignals();  // puts the ones before back
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    // The signal received since the handlers went in, or 0.
    int received() const;
    // "SIGINT" or "SIGTERM".
    static const char* name(int signal);
};

}  // namespace mps

#pragma once
// Wall-clock time spent per phase of the run, for the table at the end of the log.

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

namespace mps {

class PhaseTimers {
  public:
    // Adds the time since construction to `phase` when it goes out of scope.
    class Scope {
      public:
        Scope(PhaseTimers& timers, const std::string& phase)
            : timers_(timers), phase_(phase), start_(std::chrono::steady_clock::now()) {}
        ~Scope() {
            timers_.add(phase_,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
        }

      private:
        PhaseTimers& timers_;
        std::string phase_;
        std::chrono::steady_clock::time_point start_;
    };

    void add(const std::string& phase, double seconds);
    void print(std::ostream& out) const;
    bool empty() const { return phases_.empty(); }

  private:
    std::vector<std::pair<std::string, double>> phases_;  // in order of first use
};

}  // namespace mps

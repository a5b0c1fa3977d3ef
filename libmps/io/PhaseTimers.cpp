#include "PhaseTimers.hpp"

#include <iomanip>

namespace mps {

void PhaseTimers::add(const std::string& phase, double seconds) {
    for (auto& p : phases_)
        if (p.first == phase) {
            p.second += seconds;
            return;
        }
    phases_.emplace_back(phase, seconds);
}

void PhaseTimers::print(std::ostream& out) const {
    double total = 0;
    for (const auto& p : phases_) total += p.second;
    out << "Time per phase:\n";
    for (const auto& p : phases_)
        out << "    " << std::left << std::setw(22) << p.first << std::right << std::fixed
            << std::setprecision(3) << std::setw(10) << p.second << " s" << std::setw(8)
            << std::setprecision(1) << (total > 0 ? 100 * p.second / total : 0.0) << " %\n";
    out << "    " << std::left << std::setw(22) << "total" << std::right << std::setprecision(3)
        << std::setw(10) << total << " s\n";
    out.unsetf(std::ios::floatfield);
    out << std::setprecision(6);
}

}  // namespace mps

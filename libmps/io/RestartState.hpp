#pragma once
// The restart state written at each write time: every particle array in full
// double precision and the clock, so a resumed run continues exactly.

#include <filesystem>
#include <optional>

#include "particles/Particles.hpp"

namespace mps {

struct RestartState {
    double time = 0;
    long step = 0;
    double deltaT = 0;  // the step size the time control carries on with
    // The fluid's fastest speed of the last step (for the jump check and the backend's bounds), and its
    // courantSpeed (run/TimeControl.hpp), for the next Courant limit.
    double maxSpeed = 0, courantSpeed = 0;
    long nextFrame = 0;  // index of the next VTK/<case>_<i>.vtu
    Particles particles;
};

// restart/<time>.state, written atomically.
std::filesystem::path writeRestart(const std::filesystem::path& caseDir, const RestartState& state);
RestartState readRestart(const std::filesystem::path& file);
// The state with the latest time under <case>/restart, if any.
std::optional<std::filesystem::path> latestRestart(const std::filesystem::path& caseDir);
// Removes all but the `keep` latest states (controlDict's purgeWrite).
void purgeRestarts(const std::filesystem::path& caseDir, int keep);

}  // namespace mps

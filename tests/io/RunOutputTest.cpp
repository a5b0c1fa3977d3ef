// Whole runs on the cpu reference: the .pvd series, exact restart, and the
// divergence stop.

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "TestCase.hpp"
#include "io/RestartState.hpp"
#include "mps/ReferenceBackend.hpp"
#include "run/Simulation.hpp"

using namespace mps;

namespace {

int run(const std::filesystem::path& dir, std::string* log = nullptr) {
    Case c = readCase(dir);
    std::ostringstream out;
    int status = runSimulation(
        c, [](const StepConstants& k, std::ostream&) { return std::make_unique<ReferenceBackend>(k); }, out);
    if (log) *log = out.str();
    return status;
}

std::vector<std::pair<double, std::string>> pvdFrames(const std::filesystem::path& pvd) {
    std::vector<std::pair<double, std::string>> frames;
    const std::string text = test::readText(pvd);
    const std::regex dataset(R"re(<DataSet timestep="([^"]+)" group="" part="0" file="([^"]+)"/>)re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator();
         ++it)
        frames.emplace_back(std::stod((*it)[1]), (*it)[2]);
    return frames;
}

std::map<std::string, std::string> adjustableCase(double endTime) {
    auto files = test::smallCase2D();
    files["system/controlDict"] =
        "startFrom latestTime;\nendTime " + std::to_string(endTime) +
        ";\ndeltaT 1e-4;\nadjustTimeStep yes;\nmaxCo 0.05;\n"
        "writeControl runTime;\nwriteInterval 0.004;\nbackend { type cpu; }\n"
        "functions { pr { type probes; fields (p); probeLocations ((0.05 0.02 0)); } }\n";
    return files;
}

}  // namespace

TEST(RunOutput, PvdListsEveryFrameWithItsTime) {
    auto dir = test::writeCase("run-pvd", test::smallCase2D());
    std::string log;
    ASSERT_EQ(run(dir, &log), Success) << log;
    auto frames = pvdFrames(dir / "VTK/run-pvd.pvd");
    ASSERT_EQ(frames.size(), 3u);  // the initial state, step 5 and the end time (step 10)
    EXPECT_EQ(frames[0], std::make_pair(0.0, std::string("run-pvd_0.vtu")));
    EXPECT_NEAR(frames[1].first, 0.005, 1e-15);
    EXPECT_EQ(frames[1].second, "run-pvd_1.vtu");
    EXPECT_EQ(frames[2].first, 0.01);
    for (const auto& f : frames) EXPECT_TRUE(std::filesystem::exists(dir / "VTK" / f.second));
    EXPECT_FALSE(std::filesystem::exists(dir / "VTK/run-pvd.pvd.tmp"));
    EXPECT_NE(log.find("Time per phase:"), std::string::npos);
    EXPECT_NE(log.find("Progress 100.0 %"), std::string::npos);
    EXPECT_NE(log.find("deltaT = 0.001"), std::string::npos);
    EXPECT_NE(log.find("End\n"), std::string::npos);
}

TEST(RunOutput, AFallingBlockOfWaterFallsFreely) {
    // Far from the walls every fluid particle gets the same u* = u + g dt, so
    // the divergence and n* - n0 vanish and the pressure is zero, up to the
    // rounding of the positions: n*/n0 - 1 ~ 1e-15 times rho/dt^2 = 1e9 gives
    // pressures of ~1e-4 Pa, velocity changes of ~1e-8 m/s.
    auto files = test::smallCase2D();
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\n"
        "regions\n{\n    water { type fluid; shape box; min (0.02 0.3); max (0.08 0.36); }\n"
        "    tank { type wall; shape container; min (0 0); max (0.1 0.4); wallLayers 2; dummyLayers 2; "
        "}\n}\n";
    auto dir = test::writeCase("run-free-fall", files);
    std::string log;
    ASSERT_EQ(run(dir, &log), Success) << log;
    RestartState end = readRestart(*latestRestart(dir));
    ASSERT_EQ(end.time, 0.01);
    // Symplectic Euler over 10 steps of 1 ms: v = -g t, y = y0 - g dt^2 (1 + ... + 10).
    const double drop = 9.81 * 1e-6 * 55;
    for (std::size_t i = 0; i < end.particles.size(); ++i) {
        if (end.particles.type[i] != 0) {
            EXPECT_EQ(end.particles.y[i], end.particles.homeY[i]);
            continue;
        }
        EXPECT_NEAR(end.particles.v[i], -9.81 * 0.01, 1e-6);
        EXPECT_NEAR(end.particles.y[i], end.particles.homeY[i] - drop, 1e-9);
        EXPECT_LT(end.particles.p[i], 1e-2);
    }
}

TEST(RunOutput, WaterAtRestOnTheFloorIsPushedUpByPressure) {
    auto dir = test::writeCase("run-at-rest", test::smallCase2D());
    std::string log;
    ASSERT_EQ(run(dir, &log), Success) << log;
    EXPECT_NE(log.find("BiCGSTAB:  Solving for p, Initial residual = "), std::string::npos) << log;
    RestartState end = readRestart(*latestRestart(dir));
    double bottom = 0;
    for (std::size_t i = 0; i < end.particles.size(); ++i) {
        if (end.particles.type[i] != 0) continue;
        EXPECT_GT(end.particles.y[i], 0.0);  // no particle sinks through the floor
        if (end.particles.homeY[i] < 0.01) bottom = std::max(bottom, end.particles.p[i]);
    }
    EXPECT_GT(bottom, 100.0);  // of the order of rho g h = 490 Pa
}

// With a fixed step, a run stopped at an end time that is a whole number of
// steps away (up to rounding) and resumed takes exactly the same steps.
// Bit for bit, with the seed's surface and with surfacePressure extrapolated,
// whose surface values come from the last step's pressure (in the restart).
TEST(RunOutput, FixedStepRestartIsExact) {
    std::vector<std::vector<double>> pressures;  // of each surface choice's whole run
    for (const std::string surface : {"zero", "extrapolated"}) {
        SCOPED_TRACE(surface);
        auto files = test::smallCase2D();
        files["system/mpsSchemes"] += "surfacePressure { type " + surface + "; }\n";
        const auto control = [](double end) {
            return "startFrom latestTime;\nendTime " + std::to_string(end) +
                   ";\ndeltaT 3e-4;\nwriteControl timeStep;\nwriteInterval 7;\nbackend { type cpu; }\n";
        };
        files["system/controlDict"] = control(0.0069);  // 23 steps
        auto whole = test::writeCase("restart-fixed-whole-" + surface, files);
        ASSERT_EQ(run(whole), Success);
        files["system/controlDict"] = control(0.0021);  // 7 steps, then on to 23
        auto split = test::writeCase("restart-fixed-split-" + surface, files);
        ASSERT_EQ(run(split), Success);
        std::ofstream(split / "system/controlDict", std::ios::trunc) << control(0.0069);
        ASSERT_EQ(run(split), Success);
        RestartState a = readRestart(*latestRestart(whole)), b = readRestart(*latestRestart(split));
        EXPECT_EQ(a.step, 23);
        EXPECT_EQ(a.step, b.step);
        EXPECT_EQ(a.time, b.time);
        for (std::size_t i = 0; i < a.particles.size(); ++i) {  // bit for bit
            ASSERT_EQ(a.particles.y[i], b.particles.y[i]);
            ASSERT_EQ(a.particles.p[i], b.particles.p[i]);
        }
        pressures.push_back(a.particles.p);
    }
    // The choice is taken: the surface values raise the pressure everywhere below.
    ASSERT_EQ(pressures[0].size(), pressures[1].size());
    double raised = 0;
    for (std::size_t i = 0; i < pressures[0].size(); ++i) raised += pressures[1][i] - pressures[0][i];
    EXPECT_GT(raised / pressures[0].size(), 1.0);  // Pa, on average
}

namespace {

// The reference, sent SIGINT in its `at`-th pressure correction, as Ctrl-C or `timeout` would.
class InterruptedBackend : public ReferenceBackend {
  public:
    InterruptedBackend(const StepConstants& k, int at) : ReferenceBackend(k), at_(at) {}
    void correctByPressure(double dt) override {
        ReferenceBackend::correctByPressure(dt);
        if (++corrections_ == at_) std::raise(SIGINT);
    }

  private:
    int at_, corrections_ = 0;
};

}  // namespace

// A run told to stop ends its step, writes its state off the write schedule
// and exits as the signal asked; going on from that state gives the run that
// was never stopped, bit for bit, and the handlers are gone after the run.
TEST(RunOutput, ARunStoppedBySigintWritesItsStateAndGoesOnExactly) {
    auto files = test::smallCase2D();
    files["system/controlDict"] =
        "startFrom latestTime;\nendTime 0.0069;\ndeltaT 3e-4;\nwriteControl timeStep;\nwriteInterval 10;\n"
        "backend { type cpu; }\n";
    auto whole = test::writeCase("run-signal-whole", files);
    ASSERT_EQ(run(whole), Success);
    auto split = test::writeCase("run-signal-split", files);
    Case c = readCase(split);
    std::ostringstream out;
    const int status = runSimulation(
        c, [](const StepConstants& k, std::ostream&) { return std::make_unique<InterruptedBackend>(k, 7); }, out);
    ASSERT_EQ(status, 128 + SIGINT) << out.str();
    EXPECT_NE(out.str().find("Stopped by SIGINT at time 0.0021 (step 7): the state is written"), std::string::npos)
        << out.str();
    EXPECT_EQ(readRestart(*latestRestart(split)).step, 7);  // not step 0, the last on the schedule
    EXPECT_EQ(std::signal(SIGINT, SIG_DFL), SIG_DFL);       // the run put the handler before it back

    std::string log;
    ASSERT_EQ(run(split, &log), Success) << log;
    RestartState a = readRestart(*latestRestart(whole)), b = readRestart(*latestRestart(split));
    EXPECT_EQ(a.step, 23);
    EXPECT_EQ(b.step, 23);
    EXPECT_EQ(a.time, b.time);
    for (std::size_t i = 0; i < a.particles.size(); ++i) {  // bit for bit
        ASSERT_EQ(a.particles.x[i], b.particles.x[i]);
        ASSERT_EQ(a.particles.y[i], b.particles.y[i]);
        ASSERT_EQ(a.particles.p[i], b.particles.p[i]);
    }
}

TEST(RunOutput, RestartContinuesExactlyWhereTheFirstRunStopped) {
    auto whole = test::writeCase("restart-whole", adjustableCase(0.012));
    ASSERT_EQ(run(whole), Success);
    auto split = test::writeCase("restart-split", adjustableCase(0.008));
    ASSERT_EQ(run(split), Success);
    std::ofstream(split / "system/controlDict", std::ios::trunc)
        << adjustableCase(0.012)["system/controlDict"];
    std::string log;
    ASSERT_EQ(run(split, &log), Success);
    EXPECT_NE(log.find("Restarting from"), std::string::npos);

    RestartState a = readRestart(*latestRestart(whole)), b = readRestart(*latestRestart(split));
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.deltaT, b.deltaT);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i) {  // bit for bit
        ASSERT_EQ(a.particles.x[i], b.particles.x[i]);
        ASSERT_EQ(a.particles.y[i], b.particles.y[i]);
        ASSERT_EQ(a.particles.v[i], b.particles.v[i]);
    }
    // The series goes on: the same frames, in the same files, with the same times.
    EXPECT_EQ(pvdFrames(whole / "VTK/restart-whole.pvd").size(),
              pvdFrames(split / "VTK/restart-split.pvd").size());
    auto fa = pvdFrames(whole / "VTK/restart-whole.pvd"), fb = pvdFrames(split / "VTK/restart-split.pvd");
    for (std::size_t k = 0; k < fa.size(); ++k) EXPECT_EQ(fa[k].first, fb[k].first);
    // The probe file of the second part starts at the restart time.
    EXPECT_TRUE(std::filesystem::exists(split / "postProcessing/pr/0.008/p"));
}

TEST(RunOutput, PurgeWriteKeepsTheNewestRestartStates) {
    auto files = test::smallCase2D();
    files["system/controlDict"] += "purgeWrite 2;\nwriteInterval 2;\n";
    auto dir = test::writeCase("run-purge", files);
    ASSERT_EQ(run(dir), Success);
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir / "restart"))
        names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"0.008.state", "0.01.state"}));
    EXPECT_EQ(pvdFrames(dir / "VTK/run-purge.pvd").size(), 6u);  // every frame stays
}

TEST(RunOutput, DivergingRunWritesItsLastGoodStateAndFails) {
    auto files = test::smallCase2D();
    files["system/controlDict"] =
        "endTime 0.2;\ndeltaT 0.001;\nwriteControl timeStep;\nwriteInterval 1000;\n"
        "backend { type cpu; }\n";
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions { water { type fluid; shape box; min (0 0); max (0.1 0.05); } "
        "}\n"
        "domain { min (-0.1 -0.01); max (0.2 0.2); }\n";
    auto dir = test::writeCase("run-diverge", files);
    std::string log;
    ASSERT_EQ(run(dir, &log), Diverged);
    EXPECT_NE(log.find("Error: the run diverged at time"), std::string::npos) << log;
    EXPECT_NE(log.find("is outside the domain"), std::string::npos);
    auto frames = pvdFrames(dir / "VTK/run-diverge.pvd");
    ASSERT_EQ(frames.size(), 2u);  // the initial state and the last good one
    RestartState last = readRestart(*latestRestart(dir));
    EXPECT_EQ(last.time, frames[1].first);
    // Free fall from y = 0.005 leaves y >= -0.01 after sqrt(2 * 0.015 / g) = 0.055 s.
    EXPECT_NEAR(last.time, 0.055, 0.002);
    for (double y : last.particles.y) EXPECT_GE(y, -0.01);
}

namespace {

// test::spillingCase2D with `extra` in its controlDict.
std::filesystem::path spillingCase(const std::string& name, const std::string& extra) {
    auto files = test::spillingCase2D();
    files["system/controlDict"] += extra;
    return test::writeCase(name, files);
}

}  // namespace

// Issue 12, finding 12: a single particle leaving the domain ended a run of
// hours. A fluid particle that leaves is taken out and counted, the log and
// postProcessing/lostParticles say when, where and how many, and the run
// goes on; a restart holds the fluid that is left.
TEST(RunOutput, AFluidParticleThatLeavesTheDomainIsTakenOutAndCounted) {
    auto dir = spillingCase("run-spill", "maxLostFraction 1;\nendTime 0.14;\n");
    std::string log;
    ASSERT_EQ(run(dir, &log), Success) << log;
    // The top row reaches the domain's top at about 0.124 s (the pressure near the surface lets some go
    // earlier); the lost file has one line per particle, each outside the domain's top.
    EXPECT_NE(log.find(" fluid particles left the domain at time 0.12"), std::string::npos) << log;
    std::istringstream lostFile(test::readText(dir / "postProcessing/lostParticles/0/lostParticles"));
    std::string line;
    std::vector<int> ids;
    while (std::getline(lostFile, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        double time, x, y, z, u, v, w;
        int id;
        ASSERT_TRUE(row >> time >> id >> x >> y >> z >> u >> v >> w) << line;
        EXPECT_GT(y, 0.12);
        EXPECT_GT(v, 0);
        EXPECT_GE(time, 0.12);
        ids.push_back(id);
    }
    ASSERT_GE(ids.size(), 10u);
    EXPECT_LT(ids.size(), 50u);  // the bottom row is still in at 0.14 s
    EXPECT_NE(log.find("Lost particles: " + std::to_string(ids.size()) + " of 50 fluid particles ("),
              std::string::npos);
    RestartState last = readRestart(*latestRestart(dir));
    EXPECT_EQ(last.time, 0.14);
    EXPECT_EQ(last.particles.count(ParticleType::Fluid), 50 - ids.size());
    for (std::size_t i = 0; i < last.particles.size(); ++i)
        EXPECT_EQ(std::count(ids.begin(), ids.end(), last.particles.id[i]), 0);  // ids are kept, the lost gone

    // The run goes on from the state with fewer particles, to the last of them.
    std::ofstream(dir / "system/controlDict", std::ios::app) << "startFrom latestTime;\nendTime 0.2;\n";
    ASSERT_EQ(run(dir, &log), Success) << log;
    EXPECT_NE(log.find("Lost particles before the restart: " + std::to_string(ids.size()) + " of 50"),
              std::string::npos) << log;
    EXPECT_NE(log.find("Lost particles: 50 of 50 fluid particles (100 %) in all"), std::string::npos) << log;
    EXPECT_TRUE(std::filesystem::exists(dir / "postProcessing/lostParticles/0.14/lostParticles"));
}

// A drop with no other particle within the largest radius is spray in free flight: the step holds it to
// maxIsolatedCo (default 1) instead of maxCo. Co-limited, dt = C l0 / (g t) takes g t^2 / (2 C l0) steps to
// t: 61 at C = 1 and 306 at maxCo 0.2 to 0.35 s here; with the first step's 1e-3 s and its 20 % growth a
// step, dt = min(1.2 dt', C l0 / v) steps 72 and 308 times. The drop falls as freely either way, and a run
// stopped at a write time goes on to the state of the run that went on (the restart keeps the Courant speed
// beside the fluid's: with the fluid's alone the resumed step would be a fifth).
TEST(RunOutput, SprayInFreeFlightIsHeldToMaxIsolatedCo) {
    const auto steps = [](const std::string& name, const std::string& extra, bool restarted = false) {
        auto files = test::smallCase2D();
        files["system/particleDict"] =
            "dimensions 2;\nspacing 0.01;\n"
            "regions\n{\n    drop { type fluid; shape box; min (0.045 0.895); max (0.055 0.905); }\n"
            "    tank { type wall; shape container; min (0 0); max (0.1 1); wallLayers 2; dummyLayers 2; "
            "}\n}\n";
        files["system/controlDict"] =
            "endTime 0.35;\ndeltaT 1e-3;\nadjustTimeStep yes;\nmaxCo 0.2;\nmaxDeltaT 0.02;\n"
            "writeControl runTime;\nwriteInterval 0.35;\nbackend { type cpu; }\n" +
            extra;
        auto dir = test::writeCase(name, files);
        std::string log;
        if (restarted) {
            std::ofstream(dir / "system/controlDict", std::ios::app) << "endTime 0.2;\n";
            EXPECT_EQ(run(dir, &log), Success) << log;
            std::ofstream(dir / "system/controlDict", std::ios::app)
                << "startFrom latestTime;\nendTime 0.35;\n";
        }
        EXPECT_EQ(run(dir, &log), Success) << log;
        const RestartState end = readRestart(*latestRestart(dir));
        EXPECT_EQ(end.time, 0.35);
        EXPECT_EQ(end.particles.count(ParticleType::Fluid), 1u);
        // -g t, and y0 - g t^2 / 2 less sum(g dt^2): 1.1 cm at 72 steps.
        for (std::size_t i = 0; i < end.particles.size(); ++i)
            if (end.particles.type[i] == 0) {
                EXPECT_NEAR(end.particles.v[i], -9.81 * 0.35, 1e-9);
                EXPECT_NEAR(end.particles.y[i], 0.9 - 0.5 * 9.81 * 0.35 * 0.35, 0.015);
            }
        return std::make_pair(end.step, end.particles.y);
    };
    const long spray = steps("run-spray", "").first;
    const long held = steps("run-spray-held", "maxIsolatedCo 0.2;\n").first;
    std::printf("a drop falling 0.6 m: %ld steps with maxIsolatedCo 1, %ld at maxCo 0.2\n", spray, held);
    EXPECT_NEAR(spray, 72, 2);
    EXPECT_NEAR(held, 308, 2);
    const auto written = steps("run-spray-written", "writeInterval 0.05;\n");
    const auto resumed = steps("run-spray-restart", "writeInterval 0.05;\n", true);
    EXPECT_EQ(resumed.first, written.first);
    EXPECT_EQ(resumed.second, written.second);
}

// A step that would take the lost fluid past maxLostFraction is a divergence:
// the run stops with the state before that step, all of its fluid inside.
TEST(RunOutput, LosingMoreThanMaxLostFractionStopsTheRunAsDiverged) {
    auto dir = spillingCase("run-spill-stop", "maxLostFraction 0.3;\n");  // the second row of ten: 40 %
    std::string log;
    ASSERT_EQ(run(dir, &log), Diverged) << log;
    EXPECT_NE(log.find("Error: the run diverged at time"), std::string::npos) << log;
    EXPECT_NE(log.find("more than maxLostFraction 0.3 (system/controlDict) allows; fluid particle id"),
              std::string::npos) << log;
    RestartState last = readRestart(*latestRestart(dir));
    EXPECT_GE(last.particles.count(ParticleType::Fluid), 35u);
    for (std::size_t i = 0; i < last.particles.size(); ++i) EXPECT_LE(last.particles.y[i], 0.12);
}

// lostParticles stop: today's strict stop, at the first fluid particle out (after the step's retries).
TEST(RunOutput, LostParticlesStopEndsTheRunAtTheFirst) {
    auto dir = spillingCase("run-spill-strict", "lostParticles stop;\n");
    std::string log;
    ASSERT_EQ(run(dir, &log), Diverged) << log;
    EXPECT_NE(log.find("a fluid particle left the domain (lostParticles stop); taken again"), std::string::npos)
        << log;
    EXPECT_NE(log.find("is outside the domain"), std::string::npos) << log;
    EXPECT_FALSE(std::filesystem::exists(dir / "postProcessing/lostParticles"));
    RestartState last = readRestart(*latestRestart(dir));
    EXPECT_EQ(last.particles.count(ParticleType::Fluid), 50u);
}

namespace {

// The reference, whose 5th pressure correction kicks one fluid particle of the bottom row 2.5 l0 into the
// floor at 5 m/s, as a pressure spike under an impact does.
class KickingBackend : public ReferenceBackend {
  public:
    using ReferenceBackend::ReferenceBackend;
    void correctByPressure(double dt) override {
        ReferenceBackend::correctByPressure(dt);
        if (++corrections_ != 5) return;
        Particles& s = state();
        for (std::size_t i = 0; i < s.size() && kicked < 0; ++i)
            if (s.type[i] == MPS_FLUID && s.y[i] < 0.01 && s.x[i] > 0.04) kicked = static_cast<int>(i);
        s.y[kicked] -= 2.5 * constants().model.spacing;
        s.v[kicked] = -5;
    }
    int kicked = -1;

  private:
    int corrections_ = 0;
};

}  // namespace

// Issue 12, finding 12: fluid went through the walls under impact. With the
// fluid kept out of the walls (the default), a particle kicked into the floor
// is back on it after the step; without, it goes on through.
TEST(RunOutput, AParticleKickedIntoTheFloorStaysInTheTank) {
    for (bool guard : {true, false}) {
        auto files = test::smallCase2D();
        files["system/controlDict"] =
            "endTime 0.03;\ndeltaT 0.001;\nwriteControl timeStep;\nwriteInterval 1000;\nbackend { type cpu; }\n"
            "maxSpeedJump 0;\n";  // the retry of a jump in speed would take the step again without the kick
        if (!guard) files["system/mpsSchemes"] += "keepFluidOutOfWalls no;\n";
        auto dir = test::writeCase(guard ? "run-kick" : "run-kick-off", files);
        Case c = readCase(dir);
        std::ostringstream out;
        KickingBackend* backend = nullptr;
        const int status = runSimulation(c, [&](const StepConstants& k, std::ostream&) {
            auto b = std::make_unique<KickingBackend>(k);
            backend = b.get();
            return b;
        }, out);
        ASSERT_EQ(status, Success) << out.str();
        ASSERT_GE(backend->kicked, 0);
        const RestartState last = readRestart(*latestRestart(dir));
        double lowest = 1;
        for (std::size_t i = 0; i < last.particles.size(); ++i)
            if (last.particles.type[i] == MPS_FLUID) lowest = std::min(lowest, last.particles.y[i]);
        if (guard)
            EXPECT_GE(lowest, 0) << out.str();
        else  // through the floor's four layers (0.04 m) and out of the domain, or on its way there
            EXPECT_TRUE(lowest < -0.02 || out.str().find("Lost particles: 1 fluid particle") != std::string::npos)
                << lowest;
    }
}

namespace {

// The reference, whose pressure solves from the `from`-th on (`count` of them)
// report a residual that is not finite.
class NanResidualBackend : public ReferenceBackend {
  public:
    NanResidualBackend(const StepConstants& k, int from, int count)
        : ReferenceBackend(k), from_(from), count_(count) {}
    PressureSolveReport solvePressure() override {
        PressureSolveReport r = ReferenceBackend::solvePressure();
        ++solves_;
        if (solves_ >= from_ && solves_ < from_ + count_)
            r.initialResidual = r.finalResidual = std::numeric_limits<double>::quiet_NaN();
        return r;
    }

  private:
    int from_, count_, solves_ = 0;
};

int runNanResidual(const std::filesystem::path& dir, int from, int count, std::string& log) {
    Case c = readCase(dir);
    std::ostringstream out;
    const int status = runSimulation(
        c,
        [&](const StepConstants& k, std::ostream&) { return std::make_unique<NanResidualBackend>(k, from, count); },
        out);
    log = out.str();
    return status;
}

std::map<std::string, std::string> nanResidualCase() {
    auto files = test::smallCase2D();
    files["system/controlDict"] =
        "endTime 0.01;\ndeltaT 0.001;\nwriteControl timeStep;\nwriteInterval 1000;\nbackend { type cpu; }\n";
    return files;
}

}  // namespace

// Issue 12, finding 2 and the step retry: "Initial residual = nan" was logged
// every step and the run carried on, though the contract makes a residual
// that is not finite an error. Such a step is taken again from its start
// state at half the step; one bad solve costs a retry, and a run whose solves
// stay bad stops after maxStepRetries (3) with the last good state written.
TEST(RunOutput, AResidualThatIsNotFiniteIsRetriedAtHalfTheStep) {
    auto dir = test::writeCase("run-nan-once", nanResidualCase());
    std::string log;
    ASSERT_EQ(runNanResidual(dir, 3, 1, log), Success) << log;
    EXPECT_NE(log.find("Step 3 from time 0.002: the pressure equation's residual is not finite; taken again with "
                       "deltaT = 0.0005\n"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("\nTime = 0.0025\n"), std::string::npos);
    EXPECT_NE(log.find("\nTime = 0.01\n"), std::string::npos);
}

TEST(RunOutput, AResidualThatStaysNotFiniteStopsTheRunWithItsLastGoodState) {
    auto dir = test::writeCase("run-nan-residual", nanResidualCase());
    std::string log;
    ASSERT_EQ(runNanResidual(dir, 3, 1000, log), Diverged) << log;
    EXPECT_NE(log.find("taken again with deltaT = 0.000125\n"), std::string::npos) << log;
    EXPECT_NE(log.find("Error: the run diverged at time 0.002125 (step 3): the pressure equation's residual is not "
                       "finite (initial nan, final nan)\n"),
              std::string::npos)
        << log;
    auto frames = pvdFrames(dir / "VTK/run-nan-residual.pvd");
    ASSERT_EQ(frames.size(), 2u);  // the initial state and the last good one, after two steps
    EXPECT_NEAR(frames[1].first, 0.002, 1e-12);
}

// Issue 12, finding 11: with a fixed step 10x too large, Co went from 0.6 to
// 58 without a word. A fixed step's Courant number above 1 is warned of, and
// again each time it doubles. Free fall at dt = 0.01 s, l0 = 0.01 m: Co = g t.
TEST(RunOutput, AFixedStepThatTheFlowOutgrowsIsWarnedOf) {
    auto files = test::smallCase2D();
    files["system/controlDict"] =
        "endTime 0.5;\ndeltaT 0.01;\nwriteControl timeStep;\nwriteInterval 1000;\nbackend { type cpu; }\n";
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions { water { type fluid; shape box; min (0 0); max (0.1 0.05); } "
        "}\n"
        "domain { min (-0.1 -10); max (0.2 0.2); }\n";
    auto dir = test::writeCase("run-courant", files);
    std::string log;
    ASSERT_EQ(run(dir, &log), Success) << log;
    std::vector<double> bars;
    const std::regex warning(R"re(Warning: the step's Courant number is ([0-9.]+) \(fixed deltaT 0.01 s, fluid speed [0-9.]+ m/s\), above ([0-9.]+):)re");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), warning); it != std::sregex_iterator(); ++it) {
        EXPECT_GT(std::stod((*it)[1]), std::stod((*it)[2]));
        bars.push_back(std::stod((*it)[2]));
    }
    // Co reaches 0.49 s x 9.81 m/s^2 x 0.01 s / 0.01 m = 4.8: warned above 1, 2 and 4.
    EXPECT_EQ(bars, (std::vector<double>{1, 2, 4})) << log.substr(0, 3000);
}

// A state of format 1 (before maxIsolatedCo) has one speed, the fluid's fastest, which was the Courant speed
// then: it is read as both, and a run goes on from it.
TEST(RunOutput, AFormatOneRestartStateIsReadWithItsSpeedAsBoth) {
    auto dir = test::writeCase("run-format-1", adjustableCase(0.004));
    std::string log;
    ASSERT_EQ(run(dir, &log), Success) << log;
    const std::filesystem::path file = *latestRestart(dir);
    const RestartState now = readRestart(file);
    // Format 1: magic "clMPSrs1", dims, count, time, step, deltaT, maxSpeed, and no Courant speed after it.
    std::string bytes = test::readText(file);
    const std::size_t courantAt = 8 + 4 + 8 + 8 + 8 + 8 + 8;
    bytes[7] = '1';
    bytes.erase(courantAt, sizeof(double));
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    const RestartState old = readRestart(file);
    EXPECT_EQ(old.maxSpeed, now.maxSpeed);
    EXPECT_EQ(old.courantSpeed, now.maxSpeed);
    EXPECT_EQ(old.step, now.step);
    EXPECT_EQ(old.particles.x, now.particles.x);
    std::ofstream(dir / "system/controlDict", std::ios::app) << "endTime 0.006;\n";
    EXPECT_EQ(run(dir, &log), Success) << log;
}

#include "Simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <regex>
#include <sstream>

#include "io/PhaseTimers.hpp"
#include "io/PvdWriter.hpp"
#include "io/RestartState.hpp"
#include "io/VtuWriter.hpp"
#include "mps/WallGuard.hpp"
#include "particles/ParticleGenerator.hpp"
#include "run/FunctionObjects.hpp"
#include "run/LostParticles.hpp"
#include "run/StepVerdict.hpp"
#include "run/StopSignals.hpp"
#include "run/TimeControl.hpp"

namespace mps {

namespace {

namespace fs = std::filesystem;

// Removes the output of an earlier run that a fresh start replaces.
void clearEarlierOutput(const Case& c) {
    const std::regex frame(c.name + "_[0-9]+\\.vtu");
    if (fs::is_directory(c.dir / "VTK"))
        for (const auto& e : fs::directory_iterator(c.dir / "VTK"))
            if (std::regex_match(e.path().filename().string(), frame)) fs::remove(e.path());
    fs::remove(c.dir / "VTK" / (c.name + ".pvd"));
    fs::remove_all(c.dir / "restart");
}

class Run {
  public:
    Run(const Case& c, const BackendFactory& makeBackend, std::ostream& log, std::ostream* errors)
        : case_(c), log_(log), errors_(errors), pvd_(c.dir / "VTK" / (c.name + ".pvd")) {
        checkSolverChoice();
        start(makeBackend);
    }

    int loop();

  private:
    void checkSolverChoice() const;
    void start(const BackendFactory& makeBackend);
    void write(double time);
    void logModel(const MpsModel& m);
    void logStep(const StepReport& report);
    void logTimes();
    void logProgress(bool last);
    int diverged(const StepReport& report, double failedTime);
    // The line that says why the run stops: to the log, and to `errors` where given.
    void reportStop(const std::string& line);
    // Stops the run as diverged, with the last good state written.
    int stopWithGoodState();
    // Stops the run at the end of a step, as `signal` asked, with its state written.
    int stopOnSignal(int signal);
    // Takes the fluid particles that left the domain in the step to `time` out of the run; false,
    // with the reason reported, if that would lose more than maxLostFraction allows.
    bool takeOutLostParticles(const StepReport& report, double time);

    const Case& case_;
    std::ostream& log_;
    std::ostream* errors_;
    PhaseTimers timers_;
    PhaseTimers lostTimers_;  // the parts of "lost particles", to say what an event costs
    Particles particles_;  // host copy: fields are brought here for output
    std::unique_ptr<Backend> backend_;
    std::optional<TimeControl> clock_;
    PvdWriter pvd_;
    std::vector<std::unique_ptr<FunctionObject>> functions_;
    std::optional<LostParticles> lost_;
    long nextFrame_ = 0;
    double lastWritten_ = -1e300;
    double maxSpeed_ = 0;      // the fluid's fastest speed of the last step kept
    double courantSpeed_ = 0;  // its courantSpeed (run/TimeControl.hpp), for the next step
    double startTime_ = 0;
    long firstStep_ = 0;  // the step this run started from
    std::chrono::steady_clock::time_point wallStart_;
    double nextProgress_ = 0;
    double courantWarned_ = 1;  // a fixed step's Co above this is warned of (then the bar doubles)
};

void Run::checkSolverChoice() const {
    if (case_.pressureSolver.solver != "direct") return;
    if (case_.control.backend.type != "cpu")
        throw InputError(case_.pressureSolver.where,
                         "solver 'direct' (the SuiteSparse reference) runs on the cpu "
                         "backend only; valid with opencl: BiCGSTAB CG");
#ifndef MPS_WITH_SUITESPARSE
    throw InputError(case_.pressureSolver.where,
                     "solver 'direct' needs clMPS built with MPS_WITH_SUITESPARSE; valid here: BiCGSTAB CG");
#endif
}

void Run::start(const BackendFactory& makeBackend) {
    PhaseTimers::Scope scope(timers_, "set-up");
    const ControlSettings& control = case_.control;
    std::optional<RestartState> restart;
    std::optional<fs::path> restartFile;
    if (control.startFromLatest && (restartFile = latestRestart(case_.dir))) {
        restart = readRestart(*restartFile);
        log_ << "Restarting from " << restartFile->string() << " at time " << restart->time << "\n";
    }

    const Particles generated = generateParticles(case_);
    // A restart holds the walls as generated, and the fluid less the particles lost before it.
    const auto fits = [&](const Particles& r) {
        return r.dimensions == generated.dimensions &&
               r.count(ParticleType::Fluid) <= generated.count(ParticleType::Fluid) &&
               r.size() - r.count(ParticleType::Fluid) == generated.size() - generated.count(ParticleType::Fluid);
    };
    if (restart && !fits(restart->particles))
        throw InputError("restart state '" + restartFile->string() + "' has " +
                         std::to_string(restart->particles.size()) +
                         " particles but system/particleDict generates " + std::to_string(generated.size()) +
                         ": the geometry changed since it was written");
    particles_ = restart ? restart->particles : generated;

    const StepConstants constants = makeStepConstants(case_, generated);

    log_ << "Case: " << case_.name << " (" << fs::absolute(case_.dir).lexically_normal().string() << ")\n"
         << "Particles: " << particles_.count(ParticleType::Fluid) << " fluid, "
         << particles_.count(ParticleType::Wall) << " wall, " << particles_.count(ParticleType::Dummy)
         << " dummy (" << particles_.size() << " in all), " << constants.dimensions << "D, spacing "
         << case_.particles.spacing << " m\n";
    backend_ = makeBackend(constants, log_);  // device and program-build errors stop here, before any output
    log_ << "Backend: " << backend_->description() << "\n"
         << "Time step: deltaT " << control.deltaT << " s";
    if (control.adjustTimeStep) log_ << ", adjusted to maxCo " << control.maxCo;
    if (control.adjustTimeStep && control.maxDeltaT < 1e300)
        log_ << " and maxDeltaT " << control.maxDeltaT << " s";
    log_ << "\nWrite: every " << control.writeInterval << (control.writeByRunTime ? " s" : " steps")
         << " to VTK/" << case_.name << ".pvd (" << (control.binary ? "binary" : "ascii") << ")\n";
    logModel(constants.model);

    if (restart) {
        startTime_ = restart->time;
        clock_.emplace(control, case_.particles.spacing, restart->time, restart->step, restart->deltaT);
        maxSpeed_ = restart->maxSpeed;
        courantSpeed_ = restart->courantSpeed;
        nextFrame_ = restart->nextFrame;
        pvd_.resumeAt(restart->time);
        lastWritten_ = restart->time;
    } else {
        startTime_ = control.startTime;
        clearEarlierOutput(case_);
        clock_.emplace(control, case_.particles.spacing, control.startTime, 0, control.deltaT);
    }
    firstStep_ = clock_->step();
    backend_->setState(particles_);
    if (restart) backend_->resume(motionStates(case_, restart->time), restart->maxSpeed);
    backend_->getState(particles_);  // n and surface of the initial state
    backend_->keepGoodState();
    fs::create_directories(case_.dir / "VTK");
    functions_ = makeFunctionObjects(case_, startTime_);
    lost_.emplace(case_, startTime_, generated.count(ParticleType::Fluid));
    if (const std::size_t lost = lost_->lostSoFar(particles_))
        log_ << "Lost particles before the restart: " << lost_->describe(lost) << "\n";
    if (!restart) {
        write(startTime_);
        for (auto& f : functions_) f->execute(startTime_, *backend_);
    }
}

void Run::write(double time) {
    PhaseTimers::Scope scope(timers_, "output");
    const std::string file = case_.name + "_" + std::to_string(nextFrame_++) + ".vtu";
    writeVtu(case_.dir / "VTK" / file, particles_, case_.control.binary);
    pvd_.add(time, file);
    writeRestart(case_.dir,
                 {time, clock_->step(), clock_->deltaT(), maxSpeed_, courantSpeed_, nextFrame_, particles_});
    purgeRestarts(case_.dir, case_.control.purgeWrite);
    lastWritten_ = time;
    log_ << "Writing frame " << file << " at time " << time << "\n";
}

void Run::logModel(const MpsModel& m) {
    const SchemeSettings& s = case_.schemes;
    const PressureSolverSettings& p = case_.pressureSolver;
    log_ << "MPS: kernel " << kernelChoices().describe(s, s.kernel) << "; radii " << s.radiusNumberDensity
         << " " << s.radiusGradient << " " << s.radiusLaplacian
         << " l0 (number density, gradient, Laplacian); n0 " << m.n0NumberDensity << " " << m.n0Gradient
         << " " << m.n0Laplacian << ", lambda " << m.lambda / (m.spacing * m.spacing) << " l0^2, |F|0 "
         << m.F0 << "\n"
         << "     source " << pressureSourceChoices().describe(s, s.pressureSource) << "; surface "
         << surfaceDetectionChoices().describe(s, s.surfaceDetection) << ", pressure "
         << surfacePressureChoices().describe(s, s.surfacePressure) << "; gradient "
         << pressureGradientChoices().describe(s, s.pressureGradient) << "; pressure Laplacian "
         << pressureLaplacianChoices().describe(s, s.pressureLaplacian) << "\n"
         << "     negative pressure " << (s.clampNegativePressure ? "clamped to 0" : "kept")
         << "; collision ";
    if (s.collision)
        log_ << collisionChoices().describe(s, s.collisionType);
    else
        log_ << "off";
    log_ << "; shifting " << shiftingChoices().describe(s, s.shifting) << "; fluid kept out of the walls "
         << (s.keepFluidOutOfWalls ? "yes" : "no");
    log_ << "\n     PPE " << p.solver;
    if (p.solver != "direct")
        log_ << " (" << p.preconditioner << "), tolerance " << p.tolerance << ", relTol " << p.relTol
             << ", maxIter " << p.maxIter << ", operator "
             << (p.matrixOperator == "CSR" || case_.control.backend.type == "opencl"
                     ? p.matrixOperator
                     : "CSR (the cpu reference multiplies by its assembled matrix)");
    log_ << "\n\n";
}

void Run::logStep(const StepReport& report) {
    log_ << "Time = " << clock_->time() << "\n\n"
         << "deltaT = " << clock_->stepTaken() << "\n"
         << "Co = " << clock_->courant() << "  (max fluid speed " << report.maxFluidSpeed << " m/s)\n";
    // A fixed step the flow has outgrown: issue 12 found Co going from 0.6 to 58 without a word.
    const double courant = report.maxFluidSpeed * clock_->stepTaken() / case_.particles.spacing;
    if (!case_.control.adjustTimeStep && courant > courantWarned_) {
        log_ << "Warning: the step's Courant number is " << courant << " (fixed deltaT " << case_.control.deltaT
             << " s, fluid speed " << report.maxFluidSpeed << " m/s), above " << courantWarned_
             << ": the step is too large for this flow; adjustTimeStep yes with maxCo limits it\n";
        while (courantWarned_ < courant) courantWarned_ *= 2;
    }
    const PressureSolveReport& p = report.pressure;
    if (p.solved) {
        log_ << case_.pressureSolver.solver << ":  Solving for p, Initial residual = " << p.initialResidual
             << ", Final residual = " << p.finalResidual << ", No Iterations " << p.iterations << "\n";
        if (clock_->step() == firstStep_ + 1)
            log_ << "PPE matrix: " << particles_.size() << " rows, " << p.matrixEntries << " nonzeros\n";
        if (!p.converged)
            log_ << "Warning: the pressure solve did not converge in maxIter " << case_.pressureSolver.maxIter
                 << " (residual " << p.finalResidual << ")\n";
    }
    log_ << "\n";
}

void Run::logTimes() {
    timers_.print(log_);
    if (const PhaseTimers* phases = backend_->stepPhases()) {
        log_ << "of which, in the step:\n";
        phases->print(log_);
    }
    if (!lostTimers_.empty()) {
        log_ << "of which, in taking lost particles out:\n";
        lostTimers_.print(log_);
    }
}

void Run::logProgress(bool last) {
    const double span = case_.control.endTime - startTime_;
    const double done = span > 0 ? (clock_->time() - startTime_) / span : 1.0;
    if (!last && done < nextProgress_) return;
    nextProgress_ = std::floor(done * 20 + 1e-9) / 20 + 0.05;  // every 5 %
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
    const double eta = done > 0 ? elapsed * (1 - done) / done : 0;
    log_ << "Progress " << std::fixed << std::setprecision(1) << std::setw(5) << 100 * done << " %  time "
         << std::defaultfloat << std::setprecision(6) << clock_->time() << " s  step " << clock_->step()
         << "  elapsed " << std::fixed << std::setprecision(1) << elapsed << " s  ETA " << eta << " s\n"
         << std::defaultfloat << std::setprecision(6);
}

int Run::diverged(const StepReport& report, double failedTime) {
    Particles failed = particles_;
    backend_->getState(failed);
    const int i = report.badParticle >= 0 ? report.badParticle : report.lostParticle;
    std::ostringstream line;
    line << "Error: the run diverged at time " << failedTime << " (step " << clock_->step() + 1 << "): ";
    if (report.pressure.solved && !std::isfinite(report.pressure.finalResidual))
        line << "the pressure equation's residual is not finite (initial " << report.pressure.initialResidual
             << ", final " << report.pressure.finalResidual << ")" << (i >= 0 ? "; " : "");
    if (i >= 0)
        line << particleTypeName(failed.type[i]) << " particle id " << failed.id[i] << " at (" << failed.x[i]
             << ' ' << failed.y[i] << ' ' << failed.z[i] << ") with velocity (" << failed.u[i] << ' '
             << failed.v[i] << ' ' << failed.w[i] << ") is "
             << (std::isfinite(failed.x[i] + failed.y[i] + failed.z[i] + failed.u[i] + failed.v[i] +
                               failed.w[i])
                     ? "outside the domain"
                     : "not finite");
    reportStop(line.str());
    return stopWithGoodState();
}

void Run::reportStop(const std::string& line) {
    log_ << "\n" << line << "\n";
    if (errors_) *errors_ << line << "\n";
}

int Run::stopWithGoodState() {
    backend_->restoreGoodState();
    backend_->getState(particles_);
    if (clock_->time() > lastWritten_) write(clock_->time());
    log_ << "The last good state (time " << clock_->time() << ") is written.\n";
    logTimes();
    return Diverged;
}

bool Run::takeOutLostParticles(const StepReport& report, double time) {
    PhaseTimers::Scope scope(timers_, "lost particles");
    // On a device they are found and taken out there, and only their rows come back (at a million particles a
    // state downloaded and set again cost 0.30 s an event; RESULTS.md, "taking a lost particle out").
    std::optional<PhaseTimers::Scope> part(std::in_place, lostTimers_, "found");
    const std::vector<LeavingParticle> leaving = backend_->findLeaving(particles_);
    // The check that flagged one is in the backend's precision, findLeaving's in the backend's too.
    if (leaving.empty()) return true;
    const std::size_t total = lost_->lostSoFar(particles_) + leaving.size();
    if (lost_->tooMany(total)) {
        const auto flagged = std::find_if(leaving.begin(), leaving.end(), [&](const LeavingParticle& p) {
            return p.index == static_cast<std::size_t>(report.lostParticle);
        });
        const LeavingParticle& p = flagged != leaving.end() ? *flagged : leaving.front();
        std::ostringstream line;
        line << "Error: the run diverged at time " << time << " (step " << clock_->step() + 1 << "): "
             << lost_->describe(total) << " have left the domain, more than maxLostFraction "
             << case_.control.maxLostFraction << " (system/controlDict) allows; fluid particle id "
             << particles_.id[p.index] << " at (" << p.x << ' ' << p.y << ' ' << p.z << ") with velocity (" << p.u
             << ' ' << p.v << ' ' << p.w << ") is outside the domain";
        reportStop(line.str());
        return false;
    }
    part.emplace(lostTimers_, "on the host");
    lost_->takeOut(particles_, leaving, time, clock_->step() + 1, log_);
    part.emplace(lostTimers_, "taken out on the backend");
    backend_->takeOutLeaving(particles_);
    return true;
}

int Run::stopOnSignal(int signal) {
    if (clock_->time() > lastWritten_) {
        backend_->getState(particles_);
        write(clock_->time());
    }
    std::ostringstream line;
    line << "Stopped by " << StopSignals::name(signal) << " at time " << clock_->time() << " (step "
         << clock_->step() << "): the state is written, and `startFrom latestTime;` goes on from it";
    reportStop(line.str());
    logTimes();
    return 128 + signal;  // as a shell reports a command that a signal ended
}

int Run::loop() {
    const StopSignals stops;
    wallStart_ = std::chrono::steady_clock::now();
    log_ << "Starting time loop\n\n";
    while (!clock_->finished()) {
        double dt = 0;
        try {
            dt = clock_->nextDeltaT(courantSpeed_);
        } catch (const TimeStepCollapse& e) {
            std::ostringstream line;
            line << "Error: the run diverged at time " << clock_->time() << " (step " << clock_->step() + 1
                 << "): " << e.what();
            reportStop(line.str());
            return stopWithGoodState();
        }
        StepReport report;
        for (int retry = 0;; ++retry) {
            {
                PhaseTimers::Scope scope(timers_, "step");
                report = backend_->advance(dt, motionStates(case_, clock_->time() + dt));
            }
            const StepVerdict verdict = judgeStep(case_, report, maxSpeed_);
            if (verdict.keep) break;
            if (retry == case_.control.maxStepRetries) {
                // The contract makes a residual that is not finite an error, like a particle that is.
                if (verdict.fatal) return diverged(report, clock_->time() + dt);
                log_ << "Warning: step " << clock_->step() + 1 << " kept after " << retry
                     << " retries: " << verdict.reason << "\n";
                break;
            }
            backend_->restoreGoodState();
            dt = clock_->halveStep();
            log_ << "Step " << clock_->step() + 1 << " from time " << clock_->time() << ": " << verdict.reason
                 << "; taken again with deltaT = " << dt << "\n";
        }
        if (report.lostParticle >= 0 && case_.control.removeLostParticles &&
            !takeOutLostParticles(report, clock_->time() + dt))
            return stopWithGoodState();
        backend_->keepGoodState();
        clock_->advance();
        maxSpeed_ = report.maxFluidSpeed;
        courantSpeed_ = courantSpeed(case_.control, report);
        logStep(report);
        if (!functions_.empty()) {
            PhaseTimers::Scope scope(timers_, "function objects");
            for (auto& f : functions_) f->execute(clock_->time(), *backend_);
        }
        if (clock_->isWriteTime()) {
            {
                PhaseTimers::Scope scope(timers_, "download");
                backend_->getState(particles_);
            }
            write(clock_->time());
        }
        logProgress(clock_->finished());
        if (const int signal = stops.received(); signal && !clock_->finished()) return stopOnSignal(signal);
    }
    log_ << "\n";
    if (const std::size_t lost = lost_->lostSoFar(particles_))
        log_ << "Lost particles: " << lost_->describe(lost) << " in all\n";
    logTimes();
    log_ << "End\n";
    return Success;
}

}  // namespace

std::vector<MotionState> motionStates(const Case& c, double t) {
    std::vector<MotionState> states;
    for (const auto& m : c.motions) states.push_back({c.travelled(m.name, t), m.velocity(t)});
    return states;
}

StepConstants makeStepConstants(const Case& c, const Particles& generated) {
    StepConstants constants;
    constants.dimensions = c.particles.dimensions;
    constants.gravity = c.physics.g;
    constants.model = makeMpsModel(c);
    simulationDomain(c, generated, constants.domainMin, constants.domainMax);
    particleBox(c, generated, constants.particlesMin, constants.particlesMax);
    if (c.schemes.keepFluidOutOfWalls)
        for (const RegionSettings& r : c.particles.regions)
            if (!r.fluid) constants.solids.push_back(wallSolid(c, r));
    return constants;
}

int runSimulation(const Case& c, const BackendFactory& makeBackend, std::ostream& log, std::ostream* errors) {
    Run run(c, makeBackend, log, errors);
    return run.loop();
}

}  // namespace mps

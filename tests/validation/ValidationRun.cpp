#include "ValidationRun.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "TestCase.hpp"
#include "mps/ReferenceBackend.hpp"
#include "run/Simulation.hpp"
#ifdef MPS_WITH_OPENCL
#include "OpenClBackend.hpp"
#endif

namespace mps::test {

namespace fs = std::filesystem;

std::vector<std::string> validationBackends() {
#ifdef MPS_WITH_OPENCL
    return {"cpu", "opencl"};
#else
    return {"cpu"};
#endif
}

TutorialRun runTutorial(const std::string& name, const std::string& backend,
                        const std::string& controlDictExtra, const std::string& schemesExtra,
                        const std::string& particleDictExtra) {
    const fs::path dir = freshDir("validation-" + name + "-" + backend + (schemesExtra.empty() ? "" : "-schemes") +
                                  (particleDictExtra.empty() ? "" : "-particles")) /
                         name;
    fs::create_directories(dir);
    const fs::path source = fs::path(MPS_TUTORIALS_DIR) / name;
    for (const char* sub : {"system", "constant"})
        fs::copy(source / sub, dir / sub, fs::copy_options::recursive);
    if (!controlDictExtra.empty())
        std::ofstream(dir / "system/controlDict", std::ios::app) << controlDictExtra;
    if (!schemesExtra.empty()) std::ofstream(dir / "system/mpsSchemes", std::ios::app) << schemesExtra;
    if (!particleDictExtra.empty())
        std::ofstream(dir / "system/particleDict", std::ios::app) << particleDictExtra;
    return runCase(dir, backend);
}

TutorialRun runCase(const fs::path& dir, const std::string& backend) {
    const Case c = readCase(dir);
    std::ostringstream log;
    const int status = runSimulation(
        c,
        [&](const StepConstants& k, std::ostream& out) -> std::unique_ptr<Backend> {
#ifdef MPS_WITH_OPENCL
            if (backend == "opencl") {
                BackendSettings settings;
                settings.type = "opencl";
                settings.precision = "double";
                return makeOpenClBackend(settings, k, {!c.motions.empty()}, out);
            }
#endif
            (void)out;
            return std::make_unique<ReferenceBackend>(k);
        },
        log);
    std::ofstream(dir / "log.mpsSolver") << log.str();
    TutorialRun run;
    static_cast<metrics::CaseOutput&>(run) = metrics::readCaseOutput(dir);
    run.backend = backend;
    run.status = status;
    return run;
}

}  // namespace mps::test

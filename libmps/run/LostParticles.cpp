#include "LostParticles.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "io/TimeName.hpp"

namespace mps {

namespace {

std::filesystem::path lostFile(const Case& c, double startTime) {
    return c.dir / "postProcessing" / "lostParticles" / timeName(startTime) / "lostParticles";
}

}  // namespace

LostParticles::LostParticles(const Case& c, double startTime, std::size_t generatedFluid)
    : case_(c), startTime_(startTime), generatedFluid_(generatedFluid) {}

void LostParticles::openFile() {
    const std::filesystem::path path = lostFile(case_, startTime_);
    std::filesystem::create_directories(path.parent_path());
    file_.open(path, std::ios::trunc);
    if (!file_) throw std::runtime_error("cannot write '" + path.string() + "'");
    file_ << std::setprecision(12) << "# Fluid particles taken out of the run as they left the domain\n"
          << "# Time id x y z Ux Uy Uz\n";
}

void LostParticles::takeOut(Particles& s, const std::vector<LeavingParticle>& leaving, double time, long step,
                            std::ostream& log) {
    if (!file_.is_open()) openFile();
    std::vector<std::size_t> out;  // ascending, as findLeaving gives them
    for (const LeavingParticle& p : leaving) {
        out.push_back(p.index);
        file_ << time << ' ' << s.id[p.index] << ' ' << p.x << ' ' << p.y << ' ' << p.z << ' ' << p.u << ' ' << p.v
              << ' ' << p.w << '\n';
    }
    file_.flush();  // a run that stops keeps every row
    const LeavingParticle& first = leaving.front();
    const std::size_t count = leaving.size();
    log << "Lost particles: " << count << " fluid particle" << (count > 1 ? "s" : "") << " left the domain at time "
        << time << " (step " << step << "), " << (count > 1 ? "the first " : "") << "id " << s.id[first.index]
        << " at (" << first.x << ' ' << first.y << ' ' << first.z << ") with velocity (" << first.u << ' '
        << first.v << ' ' << first.w << "); taken out of the run (";
    s.remove(out);
    log << describe(lostSoFar(s)) << " lost so far, all in "
        << lostFile(case_, startTime_).lexically_relative(case_.dir).string() << ")\n";
}

std::size_t LostParticles::lostSoFar(const Particles& s) const {
    const std::size_t fluid = s.count(ParticleType::Fluid);
    return fluid < generatedFluid_ ? generatedFluid_ - fluid : 0;
}

bool LostParticles::tooMany(std::size_t lost) const {
    return static_cast<double>(lost) > case_.control.maxLostFraction * static_cast<double>(generatedFluid_);
}

std::string LostParticles::describe(std::size_t lost) const {
    std::ostringstream o;
    o << lost << " of " << generatedFluid_ << " fluid particles ("
      << (generatedFluid_ > 0 ? 100.0 * static_cast<double>(lost) / static_cast<double>(generatedFluid_) : 0.0)
      << " %)";
    return o.str();
}

}  // namespace mps

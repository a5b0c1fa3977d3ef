#include "Case.hpp"

namespace mps {

namespace {

Dictionary readRequired(const std::filesystem::path& dir, const std::string& relative) {
    std::filesystem::path path = dir / relative;
    if (!std::filesystem::is_regular_file(path))
        throw InputError("missing case file '" + path.string() + "'");
    return Dictionary::read(path.string());
}

}  // namespace

int Case::motionIndex(const RegionSettings& region) const {
    for (std::size_t i = 0; i < motions.size(); ++i)
        if (motions[i].name == region.motion) return static_cast<int>(i);
    return -1;
}

Case readCase(const std::filesystem::path& dir) {
    if (!std::filesystem::is_directory(dir))
        throw InputError("case folder '" + dir.string() + "' does not exist");
    Case c;
    c.dir = dir;
    c.name = std::filesystem::absolute(dir).lexically_normal().filename().string();
    if (c.name.empty())
        c.name = std::filesystem::absolute(dir).lexically_normal().parent_path().filename().string();

    c.control = readControlDict(readRequired(dir, "system/controlDict"));
    c.schemes = readMpsSchemes(readRequired(dir, "system/mpsSchemes"));
    c.pressureSolver = readMpsSolution(readRequired(dir, "system/mpsSolution"));
    c.particles = readParticleDict(readRequired(dir, "system/particleDict"));
    readTransportProperties(readRequired(dir, "constant/transportProperties"), c.physics);
    readGravity(readRequired(dir, "constant/g"), c.particles.dimensions, c.physics);
    if (std::filesystem::exists(dir / "constant/dynamicMotionDict"))
        c.motions = readMotionDict(readRequired(dir, "constant/dynamicMotionDict"));

    std::vector<std::string> motionNames;
    for (const auto& m : c.motions) motionNames.push_back(m.name);
    for (const auto& region : c.particles.regions)
        if (!region.motion.empty() && c.motionIndex(region) < 0)
            throw InputError(
                region.motionWhere,
                "unknown motion '" + region.motion + "' in region '" + region.name + "'; valid: " +
                    (motionNames.empty() ? std::string("(none: constant/dynamicMotionDict defines none)")
                                         : joinWords(motionNames)));
    return c;
}

}  // namespace mps

#include "ControlDict.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace mps {

namespace {

BackendSettings readBackend(const Dictionary& d) {
    d.checkKeys({"type", "device", "platform", "precision"});
    BackendSettings b;
    b.type = d.getChoiceOr("type", {"cpu", "opencl"}, b.type);
    if (d.found("device")) {
        if (d.getWord("device") == "auto") {
            b.device = -1;
        } else {
            long index = d.getInteger("device");
            if (index < 0) throw InputError(d.lookup("device").where, "device index must be >= 0 or auto");
            b.device = static_cast<int>(index);
            b.deviceWhere = d.lookup("device").where;
        }
    }
    std::string platform = d.getWordOr("platform", "auto");
    b.platform = platform == "auto" ? "" : platform;
    b.precision = d.getChoiceOr("precision", {"single", "double"}, b.precision);
    return b;
}

std::vector<Vector3> readLocations(const Dictionary& d, const std::string& key, std::size_t minComponents) {
    std::vector<Vector3> points;
    for (const auto& v : d.getVectorList(key)) {
        if (v.size() < minComponents || v.size() > 3)
            throw InputError(d.lookup(key).where, "each of '" + key + "' needs " +
                                                      std::to_string(minComponents) + " to 3 components");
        points.push_back({v[0], v.size() > 1 ? v[1] : 0.0, v.size() > 2 ? v[2] : 0.0});
    }
    if (points.empty()) throw InputError(d.lookup(key).where, "'" + key + "' lists no points");
    return points;
}

FunctionObjectSettings readFunction(const Entry& entry) {
    if (!entry.isDict())
        throw InputError(entry.where, "function object '" + entry.key + "' must be a dictionary");
    const Dictionary& d = *entry.dict;
    FunctionObjectSettings f;
    f.name = entry.key;
    f.where = entry.where;
    f.type = d.getChoice("type", {"probes", "elevation"});
    if (f.type == "probes") {
        d.checkKeys({"type", "fields", "probeLocations", "radius", "window", "motion", "particles"});
        f.fields = d.getWordList("fields");
        for (const auto& field : f.fields)
            if (field != "p")
                throw InputError(d.lookup("fields").where, "unknown probe field '" + field + "'; valid: p");
        f.locations = readLocations(d, "probeLocations", 2);
        if (d.found("window")) {
            f.window = d.getScalar("window");
            if (f.window < 0) throw InputError(d.lookup("window").where, "window must be >= 0 (seconds)");
        }
        f.particles = d.getChoiceOr("particles", {"all", "fluid", "wall"}, "all");
    } else {
        d.checkKeys({"type", "locations", "radius", "motion"});
        f.locations = readLocations(d, "locations", 1);
    }
    if (d.found("motion")) {  // checked against dynamicMotionDict in readCase
        f.motion = d.getWord("motion");
        f.motionWhere = d.lookup("motion").where;
    }
    if (d.found("radius")) {
        f.radius = d.getScalar("radius");
        if (f.radius <= 0) throw InputError(d.lookup("radius").where, "radius must be > 0");
    }
    return f;
}

}  // namespace

ControlSettings readControlDict(const Dictionary& d) {
    d.checkKeys({"application",  "startFrom",      "startTime",       "stopAt",        "endTime",
                 "deltaT",       "adjustTimeStep", "maxCo",           "maxIsolatedCo", "maxDeltaT",
                 "writeControl", "writeInterval",  "writeFormat",     "purgeWrite",    "maxStepRetries",
                 "maxSpeedJump", "lostParticles",  "maxLostFraction", "backend",       "functions"});
    ControlSettings c;
    c.startFromLatest = d.getChoiceOr("startFrom", {"startTime", "latestTime"}, "startTime") == "latestTime";
    c.startTime = d.getScalarOr("startTime", 0.0);
    d.getChoiceOr("stopAt", {"endTime"}, "endTime");
    c.endTime = d.getScalar("endTime");
    if (c.endTime < c.startTime)
        throw InputError(d.lookup("endTime").where, "endTime must not be before startTime");
    c.deltaT = d.getScalar("deltaT");
    if (c.deltaT <= 0) throw InputError(d.lookup("deltaT").where, "deltaT must be > 0");
    c.adjustTimeStep = d.getBoolOr("adjustTimeStep", false);
    c.maxCo = d.getScalarOr("maxCo", c.maxCo);
    // A Courant number below 1e-3 makes steps no run ends (1e-300 looped forever); above 10 no MPS run holds.
    if (!(c.maxCo >= 1e-3 && c.maxCo <= 10))
        throw InputError(d.lookup("maxCo").where, "maxCo must lie in [0.001, 10]");
    c.maxIsolatedCo = d.getScalarOr("maxIsolatedCo", c.maxIsolatedCo);
    if (!(c.maxIsolatedCo >= 1e-3 && c.maxIsolatedCo <= 10))
        throw InputError(d.lookup("maxIsolatedCo").where, "maxIsolatedCo must lie in [0.001, 10]");
    c.maxDeltaT = d.getScalarOr("maxDeltaT", c.maxDeltaT);
    if (c.maxDeltaT <= 0) throw InputError(d.lookup("maxDeltaT").where, "maxDeltaT must be > 0");
    std::string control =
        d.getChoiceOr("writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "timeStep");
    c.writeByRunTime = control != "timeStep";
    c.writeInterval = d.getScalar("writeInterval");
    if (c.writeInterval <= 0) throw InputError(d.lookup("writeInterval").where, "writeInterval must be > 0");
    if (!c.writeByRunTime && (c.writeInterval != std::floor(c.writeInterval) || c.writeInterval > 1e15))
        throw InputError(d.lookup("writeInterval").where,
                         "writeInterval counts steps with writeControl timeStep: "
                         "it must be a whole number, at most 1e15");
    c.binary = d.getChoiceOr("writeFormat", {"binary", "ascii"}, "binary") == "binary";
    const long purge = d.getIntegerOr("purgeWrite", 0);
    if (purge < 0)
        throw InputError(d.lookup("purgeWrite").where, "purgeWrite must be >= 0 (0 keeps every state)");
    c.purgeWrite = static_cast<int>(purge);
    const long retries = d.getIntegerOr("maxStepRetries", c.maxStepRetries);
    if (retries < 0 || retries > 10)
        throw InputError(d.lookup("maxStepRetries").where, "maxStepRetries must lie in [0, 10]");
    c.maxStepRetries = static_cast<int>(retries);
    c.maxSpeedJump = d.getScalarOr("maxSpeedJump", c.maxSpeedJump);
    if (c.maxSpeedJump != 0 && !(c.maxSpeedJump >= 1.5 && c.maxSpeedJump <= 1e6))
        throw InputError(d.lookup("maxSpeedJump").where, "maxSpeedJump must be 0 (off) or lie in [1.5, 1e6]");
    c.removeLostParticles = d.getChoiceOr("lostParticles", {"remove", "stop"}, "remove") == "remove";
    c.maxLostFraction = d.getScalarOr("maxLostFraction", c.maxLostFraction);
    if (!(c.maxLostFraction >= 0 && c.maxLostFraction <= 1))
        throw InputError(d.lookup("maxLostFraction").where,
                         "maxLostFraction must lie in [0, 1] (a fraction of the fluid particles)");
    if (d.found("backend")) c.backend = readBackend(d.subDict("backend"));
    if (d.found("functions"))
        for (const Entry& e : d.subDict("functions").entries()) c.functions.push_back(readFunction(e));
    for (const char* key : {"startTime", "endTime", "deltaT", "maxDeltaT", "writeInterval"})
        if (d.found(key)) c.where[key] = d.lookup(key).where;
    checkTimeSteps(c);
    return c;
}

void checkTimeSteps(const ControlSettings& c) {
    auto at = [&](const std::string& key) {
        auto w = c.where.find(key);
        return w != c.where.end() ? w->second : SourceLocation{"controlDict (" + key + ")", 0};
    };
    std::ostringstream o;
    o << std::setprecision(6);
    const double span = c.endTime - c.startTime;
    const double scale = std::max(std::fabs(c.startTime), std::fabs(c.endTime));
    const std::string far = std::fabs(c.startTime) >= std::fabs(c.endTime) ? "startTime" : "endTime";
    if (scale > maxRunTime) {
        o << far << " " << (far == "startTime" ? c.startTime : c.endTime) << " s lies beyond +-" << maxRunTime
          << " s, where the clock's steps are lost to rounding";
        throw InputError(at(far), o.str());
    }
    if (span <= 0) return;  // a run that ends where it starts takes no step
    // The steps that bound the run, each as (key, step, counts): deltaT; where the step adjusts (from
    // deltaT, growing 20 % a step) maxDeltaT and the write times, which the steps land on. deltaT counts
    // the steps only where it is fixed.
    const std::vector<std::tuple<std::string, double, bool>> steps{
        {"deltaT", c.deltaT, !c.adjustTimeStep},
        {"maxDeltaT", c.adjustTimeStep ? std::min(c.maxDeltaT, span) : span, c.adjustTimeStep},
        {"writeInterval", c.adjustTimeStep && c.writeByRunTime ? c.writeInterval : span,
         c.adjustTimeStep && c.writeByRunTime}};
    for (const auto& [key, step, counts] : steps) {
        if (counts && span / step > maxRunSteps) {
            o << key << " " << step << " s makes " << span / step << " steps from startTime " << c.startTime
              << " to endTime " << c.endTime << " s; at most " << maxRunSteps;
            throw InputError(at(key), o.str());
        }
        if (step < smallestRelativeStep * scale) {
            o << key << " " << step << " s is lost to rounding at the run's times (" << far << " "
              << (far == "startTime" ? c.startTime : c.endTime) << " s): a step must be at least "
              << smallestRelativeStep << " of them, or the clock does not advance";
            throw InputError(at(far), o.str());
        }
    }
}

}  // namespace mps

#include "ControlDict.hpp"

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
        d.checkKeys({"type", "fields", "probeLocations", "radius", "window"});
        f.fields = d.getWordList("fields");
        for (const auto& field : f.fields)
            if (field != "p")
                throw InputError(d.lookup("fields").where, "unknown probe field '" + field + "'; valid: p");
        f.locations = readLocations(d, "probeLocations", 2);
        if (d.found("window")) {
            f.window = d.getScalar("window");
            if (f.window < 0) throw InputError(d.lookup("window").where, "window must be >= 0 (seconds)");
        }
    } else {
        d.checkKeys({"type", "locations", "radius"});
        f.locations = readLocations(d, "locations", 1);
    }
    if (d.found("radius")) {
        f.radius = d.getScalar("radius");
        if (f.radius <= 0) throw InputError(d.lookup("radius").where, "radius must be > 0");
    }
    return f;
}

}  // namespace

ControlSettings readControlDict(const Dictionary& d) {
    d.checkKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT", "adjustTimeStep",
                 "maxCo", "maxDeltaT", "writeControl", "writeInterval", "writeFormat", "purgeWrite",
                 "backend", "functions"});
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
    if (c.maxCo <= 0) throw InputError(d.lookup("maxCo").where, "maxCo must be > 0");
    c.maxDeltaT = d.getScalarOr("maxDeltaT", c.maxDeltaT);
    if (c.maxDeltaT <= 0) throw InputError(d.lookup("maxDeltaT").where, "maxDeltaT must be > 0");
    std::string control =
        d.getChoiceOr("writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "timeStep");
    c.writeByRunTime = control != "timeStep";
    c.writeInterval = d.getScalar("writeInterval");
    if (c.writeInterval <= 0) throw InputError(d.lookup("writeInterval").where, "writeInterval must be > 0");
    if (!c.writeByRunTime && c.writeInterval != static_cast<long>(c.writeInterval))
        throw InputError(d.lookup("writeInterval").where,
                         "writeInterval counts steps with writeControl timeStep: "
                         "it must be a whole number");
    c.binary = d.getChoiceOr("writeFormat", {"binary", "ascii"}, "binary") == "binary";
    const long purge = d.getIntegerOr("purgeWrite", 0);
    if (purge < 0)
        throw InputError(d.lookup("purgeWrite").where, "purgeWrite must be >= 0 (0 keeps every state)");
    c.purgeWrite = static_cast<int>(purge);
    if (d.found("backend")) c.backend = readBackend(d.subDict("backend"));
    if (d.found("functions"))
        for (const Entry& e : d.subDict("functions").entries()) c.functions.push_back(readFunction(e));
    return c;
}

}  // namespace mps

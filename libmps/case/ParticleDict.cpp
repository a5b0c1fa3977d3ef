#include "ParticleDict.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace mps {

namespace {

// (x y) or (x y z) in 2D, where z is ignored; (x y z) in 3D.
Vector3 readPoint(const Dictionary& d, const std::string& key, int dimensions) {
    std::vector<double> v = d.getVector(key);
    bool ok = dimensions == 2 ? (v.size() == 2 || v.size() == 3) : v.size() == 3;
    if (!ok)
        throw InputError(d.lookup(key).where, "'" + key + "' needs " +
                                                  (dimensions == 2 ? "(x y) or (x y z)" : "(x y z)") +
                                                  " in a " + std::to_string(dimensions) + "D case");
    return {v[0], v[1], dimensions == 3 ? v[2] : 0.0};
}

void readBox(const Dictionary& d, int dimensions, Vector3& min, Vector3& max) {
    min = readPoint(d, "min", dimensions);
    max = readPoint(d, "max", dimensions);
    for (int k = 0; k < dimensions; ++k)
        if (!(max[k] > min[k]))
            throw InputError(d.lookup("max").where, "'max' must exceed 'min' in every direction");
}

int readLayers(const Dictionary& d, const std::string& key, int fallback) {
    long n = d.getIntegerOr(key, fallback);
    if (n < 0 || n > 20) throw InputError(d.lookup(key).where, "'" + key + "' must lie in [0, 20]");
    return static_cast<int>(n);
}

RegionSettings readRegion(const Entry& entry, int dimensions) {
    if (!entry.isDict()) throw InputError(entry.where, "region '" + entry.key + "' must be a dictionary");
    const Dictionary& d = *entry.dict;
    RegionSettings r;
    r.name = entry.key;
    r.where = entry.where;
    r.fluid = d.getChoice("type", {"fluid", "wall"}) == "fluid";
    if (r.fluid) {
        d.checkKeys({"type", "shape", "min", "max"});
        d.getChoice("shape", {"box"});
    } else {
        r.container = d.getChoice("shape", {"container", "box"}) == "container";
        if (r.container)
            d.checkKeys({"type", "shape", "min", "max", "wallLayers", "dummyLayers", "lid", "motion"});
        else
            d.checkKeys({"type", "shape", "min", "max", "wallLayers", "motion"});
        r.wallLayers = readLayers(d, "wallLayers", r.wallLayers);
        r.dummyLayers = r.container ? readLayers(d, "dummyLayers", r.dummyLayers) : 0;
        r.lid = r.container && d.getBoolOr("lid", false);
        if (d.found("motion")) {
            r.motion = d.getWord("motion");
            r.motionWhere = d.lookup("motion").where;
        }
    }
    readBox(d, dimensions, r.min, r.max);
    return r;
}

// The lattice points of a box at the spacing (each direction rounded up), and its size as text.
double latticePoints(const ParticleSettings& p, const RegionSettings& r, int extraLayers) {
    double points = 1;
    for (int k = 0; k < p.dimensions; ++k) points *= std::ceil((r.max[k] - r.min[k]) / p.spacing) + 2 * extraLayers;
    return points;
}

// What a region set must have for a run to mean anything: fluid, each fluid
// box at least a spacing wide, inside a container where there is one, and a
// particle count the machine can hold (estimated before anything is made).
void checkRegions(const Dictionary& d, const ParticleSettings& p) {
    std::ostringstream o;
    o << std::setprecision(6);
    const RegionSettings* fluid = nullptr;
    double particles = 0;
    for (const RegionSettings& r : p.regions) {
        particles += latticePoints(p, r, r.fluid ? 0 : r.wallLayers + r.dummyLayers);
        if (!r.fluid) continue;
        fluid = &r;
        for (int k = 0; k < p.dimensions; ++k)
            if (r.max[k] - r.min[k] < p.spacing) {
                o << "fluid region '" << r.name << "' is " << r.max[k] - r.min[k] << " m in " << "xyz"[k]
                  << ", less than the spacing " << p.spacing << " m: no particle fits";
                throw InputError(r.where, o.str());
            }
        bool inContainer = false, anyContainer = false;
        for (const RegionSettings& w : p.regions) {
            if (w.fluid || !w.container) continue;
            anyContainer = true;
            // Fluid that reaches into the walls (or the lid) is trimmed where they are; above an open top
            // it is out.
            const double into = (w.wallLayers + w.dummyLayers + 1e-9) * p.spacing;
            bool inside = true;
            for (int k = 0; k < p.dimensions; ++k)
                inside = inside && r.min[k] >= w.min[k] - into &&
                         r.max[k] <= w.max[k] + (k == p.dimensions - 1 && !w.lid ? 1e-9 * p.spacing : into);
            inContainer = inContainer || inside;
        }
        if (anyContainer && !inContainer) {
            o << "fluid region '" << r.name << "' is not inside a container: its box must lie within a "
              << "container's min and max (or reach into its walls, not above an open top)";
            throw InputError(r.where, o.str());
        }
    }
    if (fluid == nullptr) throw InputError(d.lookup("regions").where, "'regions' defines no fluid region");
    if (particles > maxParticles) {
        o << "spacing " << p.spacing << " m makes about " << particles << " particles, more than "
          << maxParticles << " (about " << particles * bytesPerParticle / 1e9
          << " GB); a coarser spacing makes fewer";
        throw InputError(d.lookup("spacing").where, o.str());
    }
}

}  // namespace

ParticleSettings readParticleDict(const Dictionary& d) {
    d.checkKeys({"dimensions", "spacing", "regions", "domain"});
    ParticleSettings p;
    long dim = d.getInteger("dimensions");
    if (dim != 2 && dim != 3) throw InputError(d.lookup("dimensions").where, "dimensions must be 2 or 3");
    p.dimensions = static_cast<int>(dim);
    p.spacing = d.getScalar("spacing");
    if (p.spacing <= 0) throw InputError(d.lookup("spacing").where, "spacing must be > 0");
    for (const Entry& e : d.subDict("regions").entries()) p.regions.push_back(readRegion(e, p.dimensions));
    if (p.regions.empty()) throw InputError(d.lookup("regions").where, "'regions' defines no region");
    if (d.found("domain")) {
        const Dictionary& box = d.subDict("domain");
        box.checkKeys({"min", "max"});
        readBox(box, p.dimensions, p.domainMin, p.domainMax);
        p.hasDomain = true;
    }
    checkRegions(d, p);
    return p;
}

}  // namespace mps

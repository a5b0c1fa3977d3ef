#include "MpsSchemes.hpp"

namespace mps {

namespace {

// Reads an optional number that must lie in [lo, hi].
double bounded(const Dictionary& d, const std::string& key, double fallback, double lo, double hi) {
    double v = d.getScalarOr(key, fallback);
    if (v < lo || v > hi)
        throw InputError(d.lookup(key).where, "'" + key + "' must lie in [" + std::to_string(lo) + ", " +
                                                  std::to_string(hi) + "], got " + std::to_string(v));
    return v;
}

}  // namespace

SchemeSettings readMpsSchemes(const Dictionary& d) {
    d.checkKeys({"kernel", "radii", "pressureSource", "surfaceDetection", "pressureGradient", "negativePressure", "collision"});
    SchemeSettings s;
    s.kernel = d.getChoiceOr("kernel", {"improved", "original"}, s.kernel);
    if (d.found("radii")) {
        const Dictionary& r = d.subDict("radii");
        r.checkKeys({"numberDensity", "gradient", "laplacian"});
        s.radiusNumberDensity = bounded(r, "numberDensity", s.radiusNumberDensity, 1.01, 10);
        s.radiusGradient = bounded(r, "gradient", s.radiusGradient, 1.01, 10);
        s.radiusLaplacian = bounded(r, "laplacian", s.radiusLaplacian, 1.01, 10);
    }
    if (d.found("pressureSource")) {
        const Dictionary& p = d.subDict("pressureSource");
        p.checkKeys({"type", "gamma"});
        s.pressureSource = p.getChoice("type", {"density", "mixed"});
        s.gamma = bounded(p, "gamma", s.gamma, 0, 1);
    }
    if (d.found("surfaceDetection")) {
        const Dictionary& f = d.subDict("surfaceDetection");
        f.checkKeys({"type", "beta", "alpha"});
        s.surfaceDetection = f.getChoice("type", {"numberDensity", "asymmetry"});
        s.beta = bounded(f, "beta", s.beta, 0, 1);
        s.alpha = bounded(f, "alpha", s.alpha, 0, 10);
    }
    if (d.found("pressureGradient")) {
        const Dictionary& g = d.subDict("pressureGradient");
        g.checkKeys({"type"});
        s.pressureGradient = g.getChoice("type", {"minimum", "symmetric"});
    }
    s.clampNegativePressure = d.getChoiceOr("negativePressure", {"clamp", "keep"}, "clamp") == "clamp";
    if (d.found("collision")) {
        const Dictionary& c = d.subDict("collision");
        c.checkKeys({"enabled", "distance", "coefficient"});
        s.collision = c.getBoolOr("enabled", s.collision);
        s.collisionDistance = bounded(c, "distance", s.collisionDistance, 0, 1);
        s.collisionCoefficient = bounded(c, "coefficient", s.collisionCoefficient, 0, 1);
    }
    return s;
}

}  // namespace mps

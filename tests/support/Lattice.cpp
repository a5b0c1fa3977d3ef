#include "Lattice.hpp"

namespace mps::test {

StepConstants latticeConstants(int dimensions, double l0, const SchemeSettings& schemes) {
    Case c;
    c.particles.dimensions = dimensions;
    c.particles.spacing = l0;
    c.schemes = schemes;
    c.physics.g = dimensions == 3 ? Vector3{0, 0, -9.81} : Vector3{0, -9.81, 0};
    StepConstants k;
    k.dimensions = dimensions;
    k.gravity = c.physics.g;
    k.domainMin = {-1e3, -1e3, -1e3};
    k.domainMax = {1e3, 1e3, 1e3};
    k.model = makeMpsModel(c);
    return k;
}

NeighbourList neighboursOf(const Particles& p, const StepConstants& k) {
    const CellList cells(p, k.model.largestRadius());
    NeighbourList list;
    list.build(cells, p, k.model.largestRadius());
    return list;
}

Particles latticeBlock(int dimensions, int nx, int ny, int nz, double l0, ParticleType type) {
    Particles p;
    p.dimensions = dimensions;
    for (int k = 0; k < (dimensions == 3 ? nz : 1); ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) p.add(i * l0, j * l0, k * l0, type, -1);
    return p;
}

}  // namespace mps::test

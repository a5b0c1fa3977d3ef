#include "VtuWriter.hpp"

#include "io/AtomicFile.hpp"

namespace mps {

void writeVtu(const std::filesystem::path& path, const Particles& particles, bool binary) {
#ifdef MPS_WITH_VTK
    writeVtuWithVtk(temporaryPath(path), particles, binary);
#else
    writeVtuBuiltin(temporaryPath(path), particles, binary);
#endif
    commitFile(path);
}

}  // namespace mps

#pragma once
// One particle frame as a VTK XML unstructured grid (.vtu): one vertex cell
// per particle, so ParaView draws them with its default settings, and the
// point arrays p, U, type, n, surface, id.

#include <filesystem>

#include "particles/Particles.hpp"

namespace mps {

// With VTK's XML writer (binary: appended, zlib-compressed) where clMPS is
// built with VTK, else with the built-in writer. Written atomically.
void writeVtu(const std::filesystem::path& path, const Particles& particles, bool binary);

// The built-in writer (binary: appended raw, uncompressed); needs no VTK.
void writeVtuBuiltin(const std::filesystem::path& path, const Particles& particles, bool binary);

#ifdef MPS_WITH_VTK
void writeVtuWithVtk(const std::filesystem::path& path, const Particles& particles, bool binary);
#endif

}  // namespace mps

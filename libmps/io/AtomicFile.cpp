#include "AtomicFile.hpp"

#include <fstream>
#include <stdexcept>

namespace mps {

std::filesystem::path temporaryPath(const std::filesystem::path& destination) {
    return destination.string() + ".tmp";
}

void commitFile(const std::filesystem::path& destination) {
    std::error_code error;
    std::filesystem::rename(temporaryPath(destination), destination, error);
    if (error) throw std::runtime_error("cannot write '" + destination.string() + "': " + error.message());
}

void writeFileAtomically(const std::filesystem::path& destination, const std::string& contents) {
    {
        std::ofstream out(temporaryPath(destination), std::ios::binary | std::ios::trunc);
        out << contents;
        if (!out) throw std::runtime_error("cannot write '" + temporaryPath(destination).string() + "'");
    }
    commitFile(destination);
}

}  // namespace mps

#include "PvdWriter.hpp"

#include <fstream>
#include <iomanip>
#include <limits>
#include <regex>
#include <sstream>

#include "io/AtomicFile.hpp"

namespace mps {

void PvdWriter::resumeAt(double time) {
    frames_.clear();
    std::ifstream in(path_);
    const std::regex dataset(R"re(<DataSet\s+timestep="([^"]+)"[^>]*file="([^"]+)")re");
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, dataset)) {
            double t = std::stod(m[1]);
            if (t <= time * (1 + 1e-12) + 1e-300) frames_.push_back({t, m[2]});
        }
    }
}

void PvdWriter::add(double time, const std::string& file) {
    frames_.push_back({time, file});
    write();
}

void PvdWriter::write() const {
    std::ostringstream out;
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& f : frames_)
        out << "    <DataSet timestep=\"" << f.time << "\" group=\"\" part=\"0\" file=\"" << f.file
            << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(path_, out.str());
}

}  // namespace mps

// caseMetrics KIND CASE_DIR [REFERENCE_DIR]: the errors of a finished run
// against its case's reference (metrics/CaseMetrics.hpp), or against the
// reference run in REFERENCE_DIR (pressureHistory), one "name value" line each,
// for tests/benchmarks/runTimeVsError. Exit status 1 with a message where
// the output cannot be read.

#include "metrics/CaseMetrics.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>

int main(int argc, char** argv) {
    if (argc != 3 && argc != 4) {
        std::cerr << "Usage: caseMetrics hydrostatic|damBreak2D|spheric2|longRun|freeSloshing|pressureFlip CASE_DIR\n"
                     "       caseMetrics pressureHistory CASE_DIR REFERENCE_DIR\n";
        return 1;
    }
    try {
        const auto run = mps::metrics::readCaseOutput(argv[2]);
        std::optional<mps::metrics::CaseOutput> reference;
        if (argc == 4) reference = mps::metrics::readCaseOutput(argv[3]);
        for (const auto& [name, value] : mps::metrics::caseMetrics(argv[1], run, reference ? &*reference : nullptr))
            std::printf("%s %.9g\n", name.c_str(), value);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    }
}

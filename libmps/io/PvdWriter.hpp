#pragma once
// VTK/<case>.pvd: the time series ParaView opens, rewritten atomically after
// every frame so that it is whole whenever it is read.

#include <filesystem>
#include <string>
#include <vector>

namespace mps {

class PvdWriter {
  public:
    struct Frame {
        double time;
        std::string file;  // relative to the .pvd
    };

    explicit PvdWriter(std::filesystem::path path) : path_(std::move(path)) {}

    // Reads the frames of an existing .pvd (a restart), keeping those up to `time`.
    void resumeAt(double time);
    void add(double time, const std::string& file);
    const std::vector<Frame>& frames() const { return frames_; }

  private:
    void write() const;

    std::filesystem::path path_;
    std::vector<Frame> frames_;
};

}  // namespace mps

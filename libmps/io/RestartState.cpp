#include "RestartState.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/AtomicFile.hpp"
#include "io/TimeName.hpp"

namespace mps {

namespace {

// Format 2 holds the Courant speed after the largest speed; a format-1 state (before maxIsolatedCo) is read
// with the one as the other, which it was then.
constexpr char magic[8] = {'c', 'l', 'M', 'P', 'S', 'r', 's', '2'};
constexpr char magicFormat1[8] = {'c', 'l', 'M', 'P', 'S', 'r', 's', '1'};

template <class T>
void put(std::ostream& out, const T& value) {
    out.write(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T>
void putArray(std::ostream& out, const std::vector<T>& values) {
    out.write(reinterpret_cast<const char*>(values.data()),
              static_cast<std::streamsize>(values.size() * sizeof(T)));
}
template <class T>
void get(std::istream& in, T& value) {
    in.read(reinterpret_cast<char*>(&value), sizeof value);
}
template <class T>
void getArray(std::istream& in, std::vector<T>& values, std::size_t n) {
    values.resize(n);
    in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

// Every array of the state, in file order.
template <class Double, class Int>
void forEachArray(Particles& p, Double onDouble, Int onInt) {
    for (auto* a : {&p.x, &p.y, &p.z, &p.u, &p.v, &p.w, &p.p, &p.n, &p.homeX, &p.homeY, &p.homeZ})
        onDouble(*a);
    for (auto* a : {&p.surface, &p.type, &p.id, &p.motion}) onInt(*a);
}

// The fixed head of a state file: magic, dimensions, particle count, time.
struct Header {
    int format = 0;
    std::int32_t dims = 0;
    std::int64_t count = 0;
    double time = 0;
};

bool readHeader(std::istream& in, Header& h) {
    char head[sizeof magic];
    in.read(head, sizeof head);
    if (!in) return false;
    if (std::memcmp(head, magic, sizeof magic) == 0)
        h.format = 2;
    else if (std::memcmp(head, magicFormat1, sizeof magic) == 0)
        h.format = 1;
    else
        return false;
    get(in, h.dims);
    get(in, h.count);
    get(in, h.time);
    return static_cast<bool>(in);
}

}  // namespace

std::filesystem::path writeRestart(const std::filesystem::path& caseDir, const RestartState& state) {
    std::filesystem::create_directories(caseDir / "restart");
    const std::filesystem::path path = caseDir / "restart" / (timeName(state.time) + ".state");
    {
        std::ofstream out(temporaryPath(path), std::ios::binary | std::ios::trunc);
        out.write(magic, sizeof magic);
        const std::int64_t n = static_cast<std::int64_t>(state.particles.size());
        put(out, static_cast<std::int32_t>(state.particles.dimensions));
        put(out, n);
        put(out, state.time);
        put(out, static_cast<std::int64_t>(state.step));
        put(out, state.deltaT);
        put(out, state.maxSpeed);
        put(out, state.courantSpeed);
        put(out, static_cast<std::int64_t>(state.nextFrame));
        Particles& p = const_cast<Particles&>(state.particles);  // forEachArray only reads here
        forEachArray(
            p, [&](std::vector<double>& a) { putArray(out, a); },
            [&](std::vector<std::int32_t>& a) { putArray(out, a); });
        if (!out) throw std::runtime_error("cannot write restart state '" + path.string() + "'");
    }
    commitFile(path);
    return path;
}

RestartState readRestart(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    Header h;
    if (!readHeader(in, h)) throw std::runtime_error("'" + file.string() + "' is not a clMPS restart state");
    RestartState s;
    s.time = h.time;
    std::int64_t step, frame;
    get(in, step);
    get(in, s.deltaT);
    get(in, s.maxSpeed);
    s.courantSpeed = s.maxSpeed;
    if (h.format >= 2) get(in, s.courantSpeed);
    get(in, frame);
    s.step = static_cast<long>(step);
    s.nextFrame = static_cast<long>(frame);
    s.particles.dimensions = h.dims;
    const std::size_t count = static_cast<std::size_t>(h.count);
    forEachArray(
        s.particles, [&](std::vector<double>& a) { getArray(in, a, count); },
        [&](std::vector<std::int32_t>& a) { getArray(in, a, count); });
    if (!in) throw std::runtime_error("restart state '" + file.string() + "' is truncated");
    return s;
}

namespace {

// Every restart state under <case>/restart with its time, oldest first.
std::vector<std::pair<double, std::filesystem::path>> restartStates(const std::filesystem::path& caseDir) {
    std::vector<std::pair<double, std::filesystem::path>> states;
    if (!std::filesystem::is_directory(caseDir / "restart")) return states;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir / "restart")) {
        if (entry.path().extension() != ".state") continue;
        std::ifstream in(entry.path(), std::ios::binary);
        Header h;
        if (readHeader(in, h)) states.emplace_back(h.time, entry.path());
    }
    std::sort(states.begin(), states.end());
    return states;
}

}  // namespace

std::optional<std::filesystem::path> latestRestart(const std::filesystem::path& caseDir) {
    auto states = restartStates(caseDir);
    if (states.empty()) return std::nullopt;
    return states.back().second;
}

void purgeRestarts(const std::filesystem::path& caseDir, int keep) {
    if (keep <= 0) return;
    auto states = restartStates(caseDir);
    for (std::size_t i = 0; i + static_cast<std::size_t>(keep) < states.size(); ++i)
        std::filesystem::remove(states[i].second);
}

}  // namespace mps

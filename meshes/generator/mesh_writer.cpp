#include "mesh_writer.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace undertow::meshes {

namespace {

P3 sub(const P3 &a, const P3 &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 cross(const P3 &a, const P3 &b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

} // namespace

double Soup::volume() const {
    double v = 0;
    for (const auto &t : tris) {
        const P3 c = cross(t[1], t[2]);
        v += t[0][0] * c[0] + t[0][1] * c[1] + t[0][2] * c[2];
    }
    return v / 6.0;
}

double Soup::area() const {
    double a = 0;
    for (const auto &t : tris) {
        const P3 c = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        a += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    }
    return a;
}

void write_binary_stl(const Soup &s, const std::string &path, const std::string &header) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path);
    char head[80] = {};
    std::memcpy(head, header.data(), std::min<size_t>(header.size(), 79));
    out.write(head, 80);
    const auto n = static_cast<uint32_t>(s.tris.size());
    out.write(reinterpret_cast<const char *>(&n), 4);
    for (const auto &t : s.tris) {
        P3 nrm = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        float rec[12];
        for (int k = 0; k < 3; ++k)
            rec[k] = len > 0 ? static_cast<float>(nrm[static_cast<size_t>(k)] / len) : 0.0f;
        for (int v = 0; v < 3; ++v)
            for (int k = 0; k < 3; ++k)
                rec[3 + 3 * v + k] =
                    static_cast<float>(t[static_cast<size_t>(v)][static_cast<size_t>(k)]);
        out.write(reinterpret_cast<const char *>(rec), sizeof rec);
        const uint16_t attr = 0;
        out.write(reinterpret_cast<const char *>(&attr), 2);
    }
}

} // namespace undertow::meshes

// Triangle soups and their binary STL form.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace undertow::meshes {

using P3 = std::array<double, 3>;

struct Soup {
    std::vector<std::array<P3, 3>> tris; // counter-clockwise seen from outside

    void add(const P3 &a, const P3 &b, const P3 &c) { tris.push_back({a, b, c}); }
    void append(const Soup &o) { tris.insert(tris.end(), o.tris.begin(), o.tris.end()); }
    double volume() const; // divergence theorem
    double area() const;
};

void write_binary_stl(const Soup &s, const std::string &path, const std::string &header);

} // namespace undertow::meshes

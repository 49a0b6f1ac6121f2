#include "undertow/sdk/netcdf_header_check.hpp"

#include <cstdint>
#include <fstream>
#include <vector>

namespace undertow {

namespace {

class Reader {
  public:
    Reader(std::vector<unsigned char> b, int version) : b_(std::move(b)), v_(version) {}
    bool u32(uint64_t &out) {
        if (pos_ + 4 > b_.size()) return false;
        out = (uint64_t{b_[pos_]} << 24) | (uint64_t{b_[pos_ + 1]} << 16) |
              (uint64_t{b_[pos_ + 2]} << 8) | b_[pos_ + 3];
        pos_ += 4;
        return true;
    }
    bool u64(uint64_t &out) {
        uint64_t hi, lo;
        if (!u32(hi) || !u32(lo)) return false;
        out = (hi << 32) | lo;
        return true;
    }
    bool count(uint64_t &out) { return v_ == 5 ? u64(out) : u32(out); } // NON_NEG
    bool offset(uint64_t &out) { return v_ == 1 ? u32(out) : u64(out); }
    bool skip(uint64_t n) {
        if (n > b_.size() - pos_) return false;
        pos_ += static_cast<size_t>(n);
        return true;
    }
    uint64_t remaining() const { return b_.size() - pos_; }
    int version() const { return v_; }

  private:
    std::vector<unsigned char> b_;
    size_t pos_ = 4;
    int v_;
};

uint64_t padded(uint64_t n) { return (n + 3) / 4 * 4; }

bool name(Reader &r, std::string &why) {
    uint64_t n;
    if (!r.count(n) || padded(n) > r.remaining())
        return why = "a name runs past the end of the header", false;
    return r.skip(padded(n));
}

bool type_size(uint64_t type, uint64_t &size) {
    switch (type) {
    case 1:
    case 2:
    case 7:
        size = 1;
        return true; // byte, char, ubyte
    case 3:
    case 8:
        size = 2;
        return true; // short, ushort
    case 4:
    case 5:
    case 9:
        size = 4;
        return true; // int, float, uint
    case 6:
    case 10:
    case 11:
        size = 8;
        return true; // double, int64, uint64
    default:
        return false;
    }
}

bool attributes(Reader &r, std::string &why) {
    uint64_t tag, n;
    if (!r.u32(tag) || !r.count(n)) return why = "truncated attribute list", false;
    if (tag == 0 && n == 0) return true;
    if (tag != 0x0C) return why = "bad attribute list tag", false;
    if (n > r.remaining() / 12) return why = "attribute count larger than the file", false;
    for (uint64_t i = 0; i < n; ++i) {
        uint64_t type, nel, size;
        if (!name(r, why)) return false;
        if (!r.u32(type) || !type_size(type, size)) return why = "bad attribute type", false;
        if (!r.count(nel) || nel > r.remaining() / size)
            return why = "attribute values larger than the file", false;
        if (!r.skip(padded(nel * size))) return why = "attribute values run past the end", false;
    }
    return true;
}

} // namespace

bool check_classic_netcdf_header(const std::string &path, std::string &why) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> head(1 << 20);
    in.read(reinterpret_cast<char *>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    if (head.size() >= 4 && head[0] == 0x89 && head[1] == 'H' && head[2] == 'D' && head[3] == 'F')
        return true;
    if (head.size() < 8 || head[0] != 'C' || head[1] != 'D' || head[2] != 'F')
        return why = "not a NetCDF file (no CDF or HDF5 signature)", false;
    const int v = head[3];
    if (v != 1 && v != 2 && v != 5)
        return why = "unknown classic NetCDF version " + std::to_string(v), false;
    // A file shorter than the header buffer has set eof, and a stream in
    // that state cannot seek: without clear() tellg gave -1, and no bound
    // below was ever checked.
    in.clear();
    in.seekg(0, std::ios::end);
    const uint64_t file_size = static_cast<uint64_t>(in.tellg());
    Reader r(std::move(head), v);
    uint64_t numrecs, tag, n;
    if (!r.count(numrecs)) return why = "truncated header", false;
    // Dimensions.
    if (!r.u32(tag) || !r.count(n)) return why = "truncated dimension list", false;
    std::vector<bool> is_record_dim; // the unlimited dimension has length 0 here
    if (!(tag == 0 && n == 0)) {
        if (tag != 0x0A) return why = "bad dimension list tag", false;
        if (n > r.remaining() / 8) return why = "dimension count larger than the file", false;
        for (uint64_t i = 0; i < n; ++i) {
            uint64_t len;
            if (!name(r, why) || !r.count(len))
                return why.empty() ? (why = "truncated dimension"), false : false;
            is_record_dim.push_back(len == 0);
        }
    }
    if (!attributes(r, why)) return false;
    // Variables.
    if (!r.u32(tag) || !r.count(n)) return why = "truncated variable list", false;
    if (tag == 0 && n == 0) return true;
    if (tag != 0x0B) return why = "bad variable list tag", false;
    if (n > r.remaining() / 16) return why = "variable count larger than the file", false;
    // Where each variable's data ends, to tell a truncated file from one with
    // strange values (a cut-off file read as zeros looked "not increasing").
    struct Extent {
        uint64_t begin, vsize;
        bool record;
    };
    std::vector<Extent> extents;
    uint64_t record_size = 0;
    for (uint64_t i = 0; i < n; ++i) {
        uint64_t ndims, type, size, vsize, begin;
        if (!name(r, why)) return false;
        if (!r.count(ndims) || ndims > 1024 || ndims > r.remaining() / 4)
            return why = "bad number of dimensions of a variable", false;
        bool record = false;
        for (uint64_t d = 0; d < ndims; ++d) {
            uint64_t id;
            if (!r.count(id)) return why = "truncated variable", false;
            if (d == 0 && id < is_record_dim.size() && is_record_dim[id]) record = true;
        }
        if (!attributes(r, why)) return false;
        if (!r.u32(type) || !type_size(type, size)) return why = "bad variable type", false;
        if (!r.count(vsize) || !r.offset(begin)) return why = "truncated variable", false;
        if (begin > file_size)
            return why = "a variable's data starts beyond the end of the file", false;
        extents.push_back({begin, vsize, record});
        if (record) record_size += vsize;
    }
    for (const Extent &e : extents) {
        if (e.vsize >= 0xFFFFFFFCull) continue; // CDF-1/2 write this for a size too large to hold
        const uint64_t records = e.record ? numrecs : 1;
        if (records == 0) continue;
        const uint64_t end = e.begin + (records - 1) * (e.record ? record_size : 0) + e.vsize;
        if (end > file_size)
            return why = "truncated: the header puts data up to byte " + std::to_string(end) +
                         ", and the file has " + std::to_string(file_size),
                   false;
    }
    return true;
}

} // namespace undertow

// The 3-D solutions' disk cache as files: its folder (this user's, private),
// files read without following a link or blocking on a FIFO, written whole
// under an exclusive temporary name and renamed into place, and the folder
// kept under its size bound (docs/hardening.md, rules 2 and 3). What a file
// holds and how it is checked is its solution's (flow_cache.cpp, the
// unbounded flow; free_surface_cache.cpp, the free-surface one).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace undertow::waves::cache_files {

inline constexpr uint64_t kFnvBasis = 14695981039346656037ull;
uint64_t fnv1a(uint64_t h, const void *data, size_t n);

// A problem with the cache costs only the next solve; it is said once per
// process, in the first model's messages that meets it.
std::string said_once(const std::string &what);

bool read_all(int fd, void *buffer, size_t bytes);

// FNV-1a of a solution file's header with its `checksum` field zero, and of
// every number after it: a file with the right header and wrong numbers is
// not a solution.
template <class Header> uint64_t content_checksum(Header h, const std::vector<double> &data) {
    h.checksum = 0;
    return fnv1a(fnv1a(kFnvBasis, &h, sizeof h), data.data(), data.size() * sizeof(double));
}

// A file at `path` opened as the cache opens its own (a test's or the
// fuzzer's copy): not following a link, not blocking on a FIFO; -1 on failure.
int open_for_reading(const std::string &path);

// Reads the solution file open at fd, and closes it, with the checks every
// solution's file gets: a regular file of this user's; its header (into
// `header`) one for these inputs, `count` saying how many numbers follow
// (nullopt: it is not); exactly that size; `checked` holding for the
// numbers (the header's checksum); every number finite. The numbers, or
// nullopt.
std::optional<std::vector<double>>
read_numbers(int fd, void *header, size_t header_bytes,
             const std::function<std::optional<size_t>()> &count,
             const std::function<bool(const std::vector<double> &)> &checked);

// The same for a Header with a `checksum` field made by content_checksum.
template <class Header>
std::optional<std::vector<double>>
read_solution_file(int fd, Header &h, const std::function<std::optional<size_t>()> &count) {
    return read_numbers(fd, &h, sizeof h, count, [&h](const std::vector<double> &data) {
        return content_checksum(h, data) == h.checksum;
    });
}

// The folder: UNDERTOW_FLOW_CACHE names it ("off": no disk cache), else
// $XDG_CACHE_HOME/undertow or ~/.cache/undertow. Opened and checked once per
// object; usable() false when it is off or cannot be used (then note() says
// why, once per process).
class Folder {
  public:
    Folder();
    ~Folder();
    Folder(const Folder &) = delete;
    Folder &operator=(const Folder &) = delete;

    bool usable() const { return fd_ >= 0; }
    const std::string &note() const { return note_; }
    // A file "flow-*.bin" of the folder opened for reading, not following a
    // link nor blocking on a FIFO planted at the name; -1 when there is none.
    int open_for_reading(const std::string &name) const;
    // header then data, as one file under `name`; then the least recently
    // written files go while the folder is over its bound. "" or the
    // problem, said once.
    std::string write(const std::string &name, const void *header, size_t header_bytes,
                      const std::vector<double> &data) const;

  private:
    std::string dir_, note_;
    int fd_ = -1;
};

} // namespace undertow::waves::cache_files

#include "elf_check.hpp"

#include <elf.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace undertow::loader {

namespace {

#if defined(__x86_64__)
constexpr unsigned kMachine = EM_X86_64;
constexpr const char *kMachineName = "x86-64";
#elif defined(__aarch64__)
constexpr unsigned kMachine = EM_AARCH64;
constexpr const char *kMachineName = "AArch64";
#else
constexpr unsigned kMachine = EM_NONE;
constexpr const char *kMachineName = "this machine";
#endif

} // namespace

bool check_elf_file(int fd, std::string &why) {
    struct stat st {};
    if (fstat(fd, &st) != 0) {
        why = std::string("cannot read file: ") + std::strerror(errno);
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        why = "not a regular file";
        return false;
    }
    Elf64_Ehdr h{};
    const ssize_t read_bytes = pread(fd, &h, sizeof(h), 0);
    if (read_bytes < 0) {
        why = std::string("cannot read file: ") + std::strerror(errno);
        return false;
    }
    const auto got = static_cast<size_t>(read_bytes);
    if (got < EI_NIDENT || std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) {
        why = "not a shared library (no ELF header)";
        return false;
    }
    if (got < sizeof(Elf32_Ehdr)) {
        why = "truncated ELF file (" + std::to_string(st.st_size) + " bytes)";
        return false;
    }
    if (h.e_ident[EI_CLASS] != ELFCLASS64) {
        why = "a 32-bit library; this process is 64-bit";
        return false;
    }
    if (got < sizeof(h)) {
        why = "truncated ELF file (" + std::to_string(st.st_size) + " bytes)";
        return false;
    }
    if (h.e_type != ET_DYN) {
        why = "an ELF file but not a shared library (e_type " + std::to_string(h.e_type) + ")";
        return false;
    }
    if (kMachine != EM_NONE && h.e_machine != kMachine) {
        why = "built for another architecture (ELF machine " + std::to_string(h.e_machine) +
              "), this process runs on " + kMachineName;
        return false;
    }
    // Section headers beyond the file's end are the usual mark of a copy cut
    // short; dlopen may otherwise map it and fail later, or not at all.
    unsigned long long sh_end =
        static_cast<unsigned long long>(h.e_shoff) +
        static_cast<unsigned long long>(h.e_shnum) * static_cast<unsigned long long>(h.e_shentsize);
    if (h.e_shoff != 0 && sh_end > static_cast<unsigned long long>(st.st_size)) {
        why = "truncated ELF file (" + std::to_string(st.st_size) + " bytes, headers need " +
              std::to_string(sh_end) + ")";
        return false;
    }
    return true;
}

} // namespace undertow::loader

// A look at a file's ELF header before dlopen, so that a text file, a
// truncated library or one built for another machine is refused with a
// message that says which, rather than dlopen's terse one.
#pragma once

#include <string>

namespace undertow::loader {

// On an open descriptor, so that what is checked is what is then opened
// (through /proc/self/fd/N), whatever happens to the name meanwhile.
bool check_elf_file(int fd, std::string &why);

} // namespace undertow::loader

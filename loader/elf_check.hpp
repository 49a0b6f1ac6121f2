// A look at a file's ELF header before dlopen, so that a text file, a
// truncated library or one built for another machine is refused with a
// message that says which, rather than dlopen's terse one.
#pragma once

#include <string>

namespace undertow::loader {

bool check_elf_file(const std::string &path, std::string &why);

} // namespace undertow::loader

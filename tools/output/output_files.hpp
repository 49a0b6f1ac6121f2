// The files one run of a tool writes, as one unit: never over a file that
// is already there unless the user said --force; each written under a
// temporary name beside its final one and renamed into place only when
// every file of the run is complete, so a failure leaves the folder as it
// was (no partial report, no half a PNG).
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace undertow::output {

class OutputFiles {
  public:
    // Creates folder if it is absent, and removes the temporaries a killed
    // run left there (their process is gone), saying so on stderr. Throws
    // undertow::Error naming the folder.
    OutputFiles(std::string folder, bool overwrite);
    ~OutputFiles(); // removes the temporaries of a run that did not commit
    OutputFiles(const OutputFiles &) = delete;
    OutputFiles &operator=(const OutputFiles &) = delete;

    // The temporary path to write `name` to. Throws when folder/name exists
    // and overwriting was not asked for, naming the file and --force.
    std::string path_for(const std::string &name);
    // The final path of a name given to path_for.
    std::string final_path(const std::string &name) const;
    // A temporary folder for writers that name their own files inside a
    // folder (figure sets): whatever they leave there is moved into place
    // by commit, under the same rule.
    std::string staging();
    // Checks that nothing would be replaced without leave, then renames every
    // temporary into place; throws before moving anything when a file is in
    // the way, and on the first failed rename.
    void commit();

  private:
    std::string folder_;
    bool overwrite_;
    bool committed_ = false;
    std::vector<std::string> names_;
    std::string staging_; // empty until asked for
};

// Throws undertow::Error "<path>: write failed (<errno text>)" when the
// stream has failed; closes it first, so that a full disk is seen.
void close_checked(std::ofstream &out, const std::string &path);

} // namespace undertow::output

#pragma once
// What every command checks about an output path before it computes anything (README
// "Robustness"): an input error (exit 2) naming the path when it is a directory, when its
// parent is not a folder, when a name is too long, when it exists and --force was not given,
// and, even with --force, when it is one of the command's own inputs (same device and inode).
// A missing parent folder is created (and said so on stderr).
#include <string>
#include <vector>

#include "dustflow/config/config.h"

namespace dustflow {

void checkOutputPath(const std::string& output, bool force, const std::vector<std::string>& inputs);

/// The files a configuration reads: the file itself, radiation.field_file, the grains' optical
/// constants, and the files of mhd.directory.
std::vector<std::string> configInputs(const Config& config);

/// Creates the missing parent folder of `output`, with a note on stderr unless `quiet`.
void createOutputFolder(const std::string& output, bool quiet);

}  // namespace dustflow

#pragma once
// What every command checks about an output path before it computes anything (docs/reliability.md): an input error (exit 2) naming the path when it is a directory, when its
// parent is not a folder, when a name is too long, when it exists and --force was not given,
// and, even with --force, when it is one of the command's own inputs (same device and inode) or
// a character or block device, a FIFO or a socket.
// A missing parent folder is created (and said so on stderr).
#include <string>
#include <vector>

#include "dustflow/config/config.h"

namespace dustflow {

void checkOutputPath(const std::string& output, bool force, const std::vector<std::string>& inputs);

/// The files a configuration reads: the file itself, radiation.field_file, the grains' optical
/// constants, and the files of mhd.directory.
std::vector<std::string> configInputs(const Config& config);

/// For --resume: removes the temporaries "<output>.tmp-<pid>" that a process no longer running
/// as dustflow left (a run killed while writing its final file), with a note on stderr unless
/// `quiet`; returns their paths. Removes nothing where /proc cannot tell a live writer.
std::vector<std::string> removeStaleTemporaries(const std::string& output, bool quiet);

/// Creates the missing parent folder of `output`, with a note on stderr unless `quiet`.
void createOutputFolder(const std::string& output, bool quiet);

}  // namespace dustflow

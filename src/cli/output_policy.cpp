#include "dustflow/cli/output_policy.h"

#include <climits>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

namespace dustflow {

namespace fs = std::filesystem;

namespace {

void checkNames(const std::string& output) {
  if (output.size() >= PATH_MAX) throw InputError(output.substr(0, 80) + "...: the output path is too long");
  for (const fs::path& part : fs::path(output)) {
    if (part.native().size() > NAME_MAX)
      throw InputError(output + ": the name '" + part.native().substr(0, 40) + "...' is longer than " +
                       std::to_string(NAME_MAX) + " characters");
  }
}

void checkParent(const std::string& output) {
  fs::path parent = fs::absolute(output).parent_path();
  std::error_code ec;
  // The nearest existing ancestor must be a folder (not a file).
  while (!parent.empty() && !fs::exists(parent, ec)) {
    if (parent == parent.parent_path()) break;
    parent = parent.parent_path();
  }
  if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    throw InputError(output + ": '" + parent.string() + "' is a file, not a folder; expected an output path in a folder");
}

/// Same device and inode, or the same path once `..` and symlinks of the existing part are
/// resolved (an output under a folder still to be created may lead back to an input).
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) return true;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a).lexically_normal(), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b).lexically_normal(), ec);
  return !ec && ca == cb;
}

/// "a character device", ... for an existing path that is neither a regular file nor a folder;
/// "" otherwise (a symbolic link is judged by what it points to).
std::string specialKind(const std::string& output) {
  std::error_code ec;
  const fs::file_status st = fs::status(output, ec);
  switch (st.type()) {
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::unknown: return "a special file";
    default: return "";
  }
}

}  // namespace

void checkOutputPath(const std::string& output, bool force, const std::vector<std::string>& inputs) {
  if (output.empty()) throw InputError("expected an output path (-o FILE)");
  checkNames(output);
  std::error_code ec;
  if (fs::is_directory(output, ec))
    throw InputError(output + ": is a directory; expected an output file name (e.g. " + output + "/out.nc)");
  const std::string special = specialKind(output);
  if (!special.empty())
    throw InputError(output + ": is " + special +
                     ", not a regular file; expected an output file name (a device, FIFO or "
                     "socket is never replaced, even with --force)");
  checkParent(output);
  for (const std::string& in : inputs) {
    if (sameFile(output, in))
      throw InputError(output + ": is an input of this command (" + in + "); choose another output file");
  }
  if (fs::exists(output, ec) && !force)
    throw InputError(output + ": the output file exists; use --force to overwrite it");
}

std::vector<std::string> configInputs(const Config& config) {
  std::vector<std::string> in = {config.source_path};
  if (!config.radiation.field_file.empty()) in.push_back(config.radiation.field_file);
  if (!config.grain.optical_constants.empty()) in.push_back(config.grain.optical_constants);
  for (const auto& g : config.grains)
    if (!g.grain.optical_constants.empty()) in.push_back(g.grain.optical_constants);
  std::error_code ec;
  const std::string& dir = config.mhd.directory;
  if (!dir.empty() && fs::is_directory(dir, ec)) {
    for (const auto& e : fs::directory_iterator(dir, ec)) in.push_back(e.path().string());
  } else if (!dir.empty()) {
    in.push_back(dir);
  }
  return in;
}

void createOutputFolder(const std::string& output, bool quiet) {
  const fs::path parent = fs::absolute(output).parent_path();
  std::error_code ec;
  if (fs::exists(parent, ec)) return;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(output + ": cannot create the folder '" + parent.string() + "': " + ec.message());
  if (!quiet) std::cerr << "dustflow: created the output folder " << parent.string() << "\n";
}

namespace {

/// Whether process `pid` is a running dustflow (its /proc/<pid>/comm).
bool isRunningDustflow(const std::string& pid) {
  std::ifstream comm("/proc/" + pid + "/comm");
  std::string name;
  return comm && std::getline(comm, name) && name == "dustflow";
}

/// The <pid> of "<output name>.tmp-<pid>", or "" for any other name.
std::string temporaryPid(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return "";
  const std::string pid = name.substr(prefix.size());
  if (pid.size() > 10) return "";
  for (char c : pid)
    if (!std::isdigit(static_cast<unsigned char>(c))) return "";
  return pid;
}

}  // namespace

std::vector<std::string> removeStaleTemporaries(const std::string& output, bool quiet) {
  std::vector<std::string> removed;
  std::error_code ec;
  if (!fs::exists("/proc/self/comm", ec)) return removed;  // no way to tell a live writer
  const fs::path out = fs::absolute(output);
  const std::string prefix = out.filename().string() + ".tmp-";
  for (const auto& e : fs::directory_iterator(out.parent_path(), ec)) {
    const std::string pid = temporaryPid(e.path().filename().string(), prefix);
    if (pid.empty() || !e.is_regular_file(ec) || isRunningDustflow(pid)) continue;
    if (!fs::remove(e.path(), ec)) continue;
    removed.push_back(e.path().string());
    if (!quiet)
      std::cerr << "dustflow: removed " << e.path().string() << ", the unfinished output of process "
                << pid << ", which has ended\n";
  }
  return removed;
}

}  // namespace dustflow

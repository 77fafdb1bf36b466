#pragma once
// Test helpers for the netCDF writers: read files back with the netCDF C API (independently of
// NetcdfFile), scratch directories, and running external readers (xarray, ncdump).
#include <netcdf.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dustflow::test {

inline void ncOk(int status, const std::string& what) {
  if (status != NC_NOERR) throw std::runtime_error(what + ": " + nc_strerror(status));
}

/// A netCDF file opened read-only with nc_open; closed by the destructor.
class NcReader {
 public:
  explicit NcReader(const std::string& path) : path_(path) {
    ncOk(nc_open(path.c_str(), NC_NOWRITE, &ncid_), "nc_open " + path);
  }
  ~NcReader() { nc_close(ncid_); }
  NcReader(const NcReader&) = delete;
  NcReader& operator=(const NcReader&) = delete;

  int id() const { return ncid_; }

  bool hasDim(const std::string& name) const {
    int dim_id = -1;
    return nc_inq_dimid(ncid_, name.c_str(), &dim_id) == NC_NOERR;
  }
  std::size_t dimLength(const std::string& name) const {
    int dim_id = -1;
    std::size_t length = 0;
    ncOk(nc_inq_dimid(ncid_, name.c_str(), &dim_id), "nc_inq_dimid " + name);
    ncOk(nc_inq_dimlen(ncid_, dim_id, &length), "nc_inq_dimlen " + name);
    return length;
  }

  int varId(const std::string& name) const {
    int var_id = -1;
    ncOk(nc_inq_varid(ncid_, name.c_str(), &var_id), "nc_inq_varid " + name);
    return var_id;
  }
  nc_type varType(const std::string& name) const {
    nc_type type = NC_NAT;
    ncOk(nc_inq_vartype(ncid_, varId(name), &type), "nc_inq_vartype " + name);
    return type;
  }
  std::vector<std::string> varDims(const std::string& name) const {
    int ndims = 0;
    int dim_ids[NC_MAX_VAR_DIMS];
    ncOk(nc_inq_var(ncid_, varId(name), nullptr, nullptr, &ndims, dim_ids, nullptr), "nc_inq_var");
    std::vector<std::string> names;
    for (int i = 0; i < ndims; ++i) {
      char dim_name[NC_MAX_NAME + 1];
      ncOk(nc_inq_dimname(ncid_, dim_ids[i], dim_name), "nc_inq_dimname");
      names.emplace_back(dim_name);
    }
    return names;
  }
  std::size_t varSize(const std::string& name) const {
    std::size_t n = 1;
    for (const std::string& d : varDims(name)) n *= dimLength(d);
    return n;
  }
  std::vector<std::string> varNames() const {
    int nvars = 0;
    ncOk(nc_inq_nvars(ncid_, &nvars), "nc_inq_nvars");
    std::vector<std::string> names;
    for (int i = 0; i < nvars; ++i) {
      char name[NC_MAX_NAME + 1];
      ncOk(nc_inq_varname(ncid_, i, name), "nc_inq_varname");
      names.emplace_back(name);
    }
    return names;
  }

  std::vector<double> doubles(const std::string& name) const {
    std::vector<double> v(varSize(name));
    if (!v.empty()) ncOk(nc_get_var_double(ncid_, varId(name), v.data()), "get " + name);
    return v;
  }
  std::vector<int> ints(const std::string& name) const {
    std::vector<int> v(varSize(name));
    if (!v.empty()) ncOk(nc_get_var_int(ncid_, varId(name), v.data()), "get " + name);
    return v;
  }
  std::vector<long long> int64s(const std::string& name) const {
    std::vector<long long> v(varSize(name));
    if (!v.empty()) ncOk(nc_get_var_longlong(ncid_, varId(name), v.data()), "get " + name);
    return v;
  }
  std::vector<std::string> strings(const std::string& name) const {
    std::vector<char*> raw(varSize(name), nullptr);
    if (raw.empty()) return {};
    ncOk(nc_get_var_string(ncid_, varId(name), raw.data()), "get " + name);
    std::vector<std::string> v(raw.begin(), raw.end());
    nc_free_string(raw.size(), raw.data());
    return v;
  }

  /// var = "" selects the global attributes.
  bool hasAttribute(const std::string& var, const std::string& att) const {
    std::size_t length = 0;
    return nc_inq_attlen(ncid_, attVar(var), att.c_str(), &length) == NC_NOERR;
  }
  std::string text(const std::string& var, const std::string& att) const {
    std::size_t length = 0;
    nc_type type = NC_NAT;
    ncOk(nc_inq_att(ncid_, attVar(var), att.c_str(), &type, &length), "nc_inq_att " + att);
    if (type != NC_CHAR) throw std::runtime_error(var + ":" + att + " is not NC_CHAR");
    std::string value(length, '\0');
    ncOk(nc_get_att_text(ncid_, attVar(var), att.c_str(), value.data()), "get att " + att);
    return value;
  }
  std::vector<int> intAttribute(const std::string& var, const std::string& att) const {
    std::size_t length = 0;
    ncOk(nc_inq_attlen(ncid_, attVar(var), att.c_str(), &length), "nc_inq_attlen " + att);
    std::vector<int> values(length);
    ncOk(nc_get_att_int(ncid_, attVar(var), att.c_str(), values.data()), "get att " + att);
    return values;
  }
  nc_type attributeType(const std::string& var, const std::string& att) const {
    nc_type type = NC_NAT;
    ncOk(nc_inq_atttype(ncid_, attVar(var), att.c_str(), &type), "nc_inq_atttype " + att);
    return type;
  }
  double doubleAttribute(const std::string& var, const std::string& att) const {
    double value = 0.0;
    ncOk(nc_get_att_double(ncid_, attVar(var), att.c_str(), &value), "get att " + att);
    return value;
  }

 private:
  int attVar(const std::string& var) const { return var.empty() ? NC_GLOBAL : varId(var); }

  std::string path_;
  int ncid_ = -1;
};

/// A fresh directory under the system temporary directory, removed with its contents.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "dustflow_io_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

  /// Names of all entries, recursively, relative to the directory.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::recursive_directory_iterator(path_)) {
      names.push_back(std::filesystem::relative(e.path(), path_).string());
    }
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline std::string shellQuote(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// Runs `command` with /bin/sh; returns its exit status (-1 if it did not exit normally).
inline int runCommand(const std::string& command) {
  const int status = std::system(command.c_str());
  return (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
}

/// The exit code and the captured output (stdout and stderr) of a shell command.
struct CommandResult {
  int exit_code = -1;  // 128 + N for a command killed by signal N
  std::string output;
};

/// Runs `command` with /bin/sh through popen, stderr folded into stdout ("2>&1" appended).
inline CommandResult runCaptured(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : (WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1);
  return r;
}

/// Writes `text` to `path` (test inputs).
inline void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline constexpr const char* kSystemPython = "/usr/bin/python3";

/// True when /usr/bin/python3 exists and can import xarray and netCDF4.
inline bool systemXarrayAvailable() {
  if (!std::filesystem::exists(kSystemPython)) return false;
  return runCommand(std::string(kSystemPython) + " -c 'import xarray, netCDF4' >/dev/null 2>&1") ==
         0;
}

/// Runs `python_code` with the system python; sys.argv[1] is `path`. Returns the exit status.
inline int runSystemPython(const std::string& python_code, const std::string& path) {
  return runCommand(std::string(kSystemPython) + " -c " + shellQuote(python_code) + " " +
                    shellQuote(path));
}

inline bool ncdumpAvailable() { return runCommand("command -v ncdump >/dev/null 2>&1") == 0; }

}  // namespace dustflow::test

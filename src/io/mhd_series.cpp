// MHD snapshot series from a PLUTO folder or one netCDF file with a time dimension
// (docs/ttau_wind.md "netCDF series"; layout in include/dustflow/io/mhd_series.h).
#include "dustflow/io/mhd_series.h"

#include <netcdf.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "dustflow/core/input_error.h"
#include "dustflow/io/cf_attributes.h"
#include "dustflow/io/netcdf_file.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/version.h"
#include "dustflow/io/netcdf_lock.h"

namespace dustflow {
namespace {

// --- PLUTO folder -----------------------------------------------------------------------------

class PlutoMhdSeries final : public MhdSeries {
 public:
  PlutoMhdSeries(const std::string& dir, const std::string& format)
      : s_(PlutoSeries::open(dir, format)) {}
  const std::string& source() const override { return s_.directory(); }
  bool singleFile() const override { return false; }
  const PlutoGrid& grid() const override { return s_.grid(); }
  std::size_t size() const override { return s_.size(); }
  double time(std::size_t k) const override { return s_.list().dumps.at(k).time; }
  int dumpIndex(std::size_t k) const override { return s_.list().dumps.at(k).index; }
  std::vector<std::string> variables(std::size_t k) const override {
    return s_.list().dumps.at(k).variables;
  }
  bool singlePrecision() const override { return s_.precision() == PlutoPrecision::Single; }
  std::vector<std::vector<double>> read(std::size_t k,
                                        const std::vector<std::string>& names) const override {
    return s_.read(k, names);
  }
  std::string where(std::size_t k, const std::string& name) const override {
    return s_.dumpPath(k, name);
  }
  double recordedDensityUnit_kg_m3() const override {
    return recordedUnit("density_unit_kg_m3", true);
  }
  double recordedTimeUnit_s() const override { return recordedUnit("time_unit_s", false); }

 private:
  /// A positive number `key` of DIR/dustflow_wind.toml (make-wind); 0 without the file, or
  /// without the key when it is optional (files of make-wind before time_unit_s was written).
  double recordedUnit(const char* key, bool required) const {
    const std::string path = s_.directory() + "/dustflow_wind.toml";
    if (!std::filesystem::exists(path)) return 0.0;
    try {
      const toml::table t = toml::parse_file(path);
      if (!required && !t.contains(key)) return 0.0;
      const auto v = t[key].value<double>();
      if (!v || !(*v > 0.0) || !std::isfinite(*v))
        throw InputError(path + ": expected " + key + " = a number > 0");
      return *v;
    } catch (const toml::parse_error& e) {
      throw InputError(path + ": " + std::string(e.description()));
    }
  }

  PlutoSeries s_;
};

// --- netCDF file ------------------------------------------------------------------------------

const char* const kFormat = "mhd_series 1";

PlutoGeometry parseGeometry(const std::string& text, const std::string& path) {
  for (PlutoGeometry g : {PlutoGeometry::Cartesian, PlutoGeometry::Cylindrical,
                          PlutoGeometry::Polar, PlutoGeometry::Spherical})
    if (text == toString(g)) return g;
  throw InputError(path + ": global attribute pluto_geometry (or geometry) = '" + text +
                   "'; expected CARTESIAN, CYLINDRICAL, POLAR or SPHERICAL");
}

constexpr const char* kAxisDim[3] = {"x1", "x2", "x3"};  // PLUTO's axes as netCDF dimensions

class NetcdfMhdSeries final : public MhdSeries {
 public:
  explicit NetcdfMhdSeries(const std::string& path) : path_(path) {
    const NetcdfLock lock;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw InputError(path + ": is a folder; expected a netCDF MHD series file");
    const int st = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (st != NC_NOERR) {
      const std::string cut = netcdfTruncation(path);
      if (!cut.empty())
        throw InputError(path + ": " + cut + "; expected the whole file (was it copied in full?)");
      throw InputError(path + ": cannot open as netCDF (" + nc_strerror(st) + ")");
    }
    try {
      checkNetcdfWhole(path, id_);
      load();
    } catch (...) {
      nc_close(id_);
      throw;
    }
  }
  ~NetcdfMhdSeries() override {
    const NetcdfLock lock;
    nc_close(id_);
  }

  const std::string& source() const override { return path_; }
  bool singleFile() const override { return true; }
  const PlutoGrid& grid() const override { return grid_; }
  std::size_t size() const override { return times_.size(); }
  double time(std::size_t k) const override { return times_.at(k); }
  int dumpIndex(std::size_t k) const override { return index_.at(k); }
  std::vector<std::string> variables(std::size_t) const override { return fields_; }
  bool singlePrecision() const override { return single_; }
  std::string where(std::size_t k, const std::string&) const override {
    return path_ + "[time " + std::to_string(k) + "]";
  }
  double recordedDensityUnit_kg_m3() const override { return rho0_; }
  double recordedTimeUnit_s() const override { return t0_s_; }

  std::vector<std::vector<double>> read(std::size_t k,
                                        const std::vector<std::string>& names) const override {
    if (k >= size()) throw InputError(path_ + ": snapshot " + std::to_string(k) + " out of range");
    const NetcdfLock lock;
    const std::size_t n1 = grid_.x[0].size(), n2 = grid_.x[1].size(), n3 = grid_.x[2].size();
    std::vector<std::vector<double>> out;
    for (const auto& name : names) {
      int var = -1;
      if (nc_inq_varid(id_, name.c_str(), &var) != NC_NOERR || !isField(name))
        throw InputError(path_ + ": variable '" + name +
                         "' not found; fields in the file:" + fieldList());
      std::vector<double> v(n1 * n2 * n3);
      const std::size_t start[4] = {k, 0, 0, 0}, count[4] = {1, n3, n2, n1};
      const int st = nc_get_vara_double(id_, var, start, count, v.data());
      if (st != NC_NOERR)
        throw InputError(path_ + ": reading '" + name + "' at time " + std::to_string(k) + ": " +
                         nc_strerror(st));
      for (std::size_t c = 0; c < v.size(); ++c) {
        if (std::isfinite(v[c])) continue;
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "non-finite value %g of '%s' at time %zu, cell (%zu, %zu, %zu)", v[c],
                      name.c_str(), k, c % n1 + 1, c / n1 % n2 + 1, c / (n1 * n2) + 1);
        throw InputError(path_ + ": " + buf + "; expected finite numbers");
      }
      out.push_back(std::move(v));
    }
    return out;
  }

 private:
  bool isField(const std::string& name) const {
    for (const auto& f : fields_)
      if (f == name) return true;
    return false;
  }
  std::string fieldList() const {
    std::string s;
    for (const auto& f : fields_) s += " " + f;
    return s.empty() ? " (none)" : s;
  }
  std::string textAttribute(const char* name, bool required) const {
    std::size_t len = 0;
    nc_type type = NC_NAT;
    if (nc_inq_att(id_, NC_GLOBAL, name, &type, &len) != NC_NOERR || type != NC_CHAR) {
      if (required) throw InputError(path_ + ": global text attribute '" + name + "' missing");
      return "";
    }
    std::string s(len, '\0');
    nc_get_att_text(id_, NC_GLOBAL, name, &s[0]);
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  std::size_t dim(const char* name) const {
    int d = -1;
    std::size_t len = 0;
    if (nc_inq_dimid(id_, name, &d) != NC_NOERR)
      throw InputError(path_ + ": dimension '" + std::string(name) + "' missing");
    nc_inq_dimlen(id_, d, &len);
    return len;
  }
  std::vector<double> vector1(const std::string& name, const char* dim_name,
                              std::size_t expected) const {
    int var = -1, nd = 0, dims[NC_MAX_VAR_DIMS];
    if (nc_inq_varid(id_, name.c_str(), &var) != NC_NOERR)
      throw InputError(path_ + ": variable '" + name + "' missing");
    nc_inq_var(id_, var, nullptr, nullptr, &nd, dims, nullptr);
    int want = -1;
    nc_inq_dimid(id_, dim_name, &want);
    if (nd != 1 || dims[0] != want)
      throw InputError(path_ + ": variable '" + name + "' must have the single dimension '" +
                       dim_name + "'");
    std::vector<double> v(expected);
    if (expected > 0)
      checkNetcdf(nc_get_var_double(id_, var, v.data()), "nc_get_var " + name, path_);
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(path_ + ": non-finite value in '" + name + "'");
    return v;
  }

  void load() {
    const std::string fmt = textAttribute("dustflow_format", true);
    if (fmt != kFormat)
      throw InputError(path_ + ": dustflow_format = '" + fmt + "'; expected '" + kFormat + "'");
    if (nc_get_att_double(id_, NC_GLOBAL, "density_unit_kg_m3", &rho0_) != NC_NOERR) rho0_ = 0.0;
    if (!(rho0_ >= 0.0) || !std::isfinite(rho0_))
      throw InputError(path_ + ": global attribute density_unit_kg_m3 must be > 0");
    if (nc_get_att_double(id_, NC_GLOBAL, "time_unit_s", &t0_s_) != NC_NOERR) t0_s_ = 0.0;
    if (!(t0_s_ >= 0.0) || !std::isfinite(t0_s_))
      throw InputError(path_ + ": global attribute time_unit_s must be > 0");
    loadGrid();
    loadTimes();
    loadFieldNames();
  }

  /// The geometry, the dimensions and the cell edges of x1, x2, x3 (increasing).
  void loadGrid() {
    std::string geometry = textAttribute("pluto_geometry", false);
    if (geometry.empty()) geometry = textAttribute("geometry", false);  // the former name
    if (geometry.empty())
      throw InputError(path_ + ": global text attribute 'pluto_geometry' missing (expected "
                               "CARTESIAN, CYLINDRICAL, POLAR or SPHERICAL)");
    grid_.geometry = parseGeometry(geometry, path_);
    grid_.version = textAttribute("pluto_version", false);
    int dims_attr = 0;
    if (nc_get_att_int(id_, NC_GLOBAL, "dimensions", &dims_attr) != NC_NOERR)
      throw InputError(path_ + ": global integer attribute 'dimensions' missing");
    grid_.dimensions = dims_attr;
    for (int a = 0; a < 3; ++a) {
      const std::size_t n = dim(kAxisDim[a]);
      if (n == 0) throw InputError(path_ + ": dimension '" + kAxisDim[a] + "' has length 0");
      PlutoAxis& ax = grid_.x[a];
      ax.left = vector1(std::string(kAxisDim[a]) + "_left", kAxisDim[a], n);
      ax.right = vector1(std::string(kAxisDim[a]) + "_right", kAxisDim[a], n);
      for (std::size_t i = 0; i < n; ++i) {
        if (!(ax.right[i] > ax.left[i]) || (i > 0 && !(ax.left[i] >= ax.left[i - 1]))) {
          throw InputError(path_ + ": " + kAxisDim[a] + " cell " + std::to_string(i) +
                           ": edges must increase (left < right, cells in order)");
        }
      }
    }
  }

  /// The snapshot times (strictly increasing) and their dump indices.
  void loadTimes() {
    const std::size_t nt = dim("time");
    if (nt == 0) throw InputError(path_ + ": the time dimension is empty (no snapshots)");
    const char* name = "time";
    times_ = codeTimes(nt, name);
    for (std::size_t k = 1; k < nt; ++k) {
      if (!(times_[k] > times_[k - 1])) {
        std::ostringstream os;
        os.precision(10);
        os << path_ << ": " << name << "[" << k << "] = " << times_[k] << " does not increase ("
           << name << "[" << k - 1 << "] = " << times_[k - 1]
           << "); expected strictly increasing snapshot times";
        throw InputError(os.str());
      }
    }
    index_.resize(nt);
    int var = -1;
    if (nc_inq_varid(id_, "dump_index", &var) == NC_NOERR) {
      checkNetcdf(nc_get_var_int(id_, var, index_.data()), "nc_get_var dump_index", path_);
    } else {
      for (std::size_t k = 0; k < nt; ++k) index_[k] = static_cast<int>(k);
    }
  }

  /// The snapshot times in code units: code_time, else `time` in code units (units "1", the
  /// files without t0 and those written before code_time), else `time` in days since an epoch
  /// (CF-1.8 section 4.4) over the code time unit t0 [s] of time_unit_s.
  /// `name`: the variable read.
  std::vector<double> codeTimes(std::size_t nt, const char*& name) const {
    int var = -1;
    if (nc_inq_varid(id_, "code_time", &var) == NC_NOERR) {
      name = "code_time";
      return vector1("code_time", "time", nt);
    }
    name = "time";
    std::vector<double> t = vector1("time", "time", nt);
    nc_inq_varid(id_, "time", &var);
    std::size_t len = 0;
    std::string units;
    if (nc_inq_attlen(id_, var, "units", &len) == NC_NOERR) {
      units.assign(len, '\0');
      nc_get_att_text(id_, var, "units", &units[0]);
    }
    if (units.find(" since ") == std::string::npos) return t;
    if (units.rfind("days since ", 0) != 0 || !(t0_s_ > 0.0))
      throw InputError(path_ + ": time:units = '" + units +
                       "'; expected a code_time variable, time in code units (\"1\"), or "
                       "\"days since ...\" with the global attribute time_unit_s (t0 [s])");
    for (double& x : t) x = x * 86400.0 / t0_s_;  // elapsed days -> code time
    return t;
  }

  /// The field variables: every 4-D float32 or float64 variable over (time, x3, x2, x1).
  void loadFieldNames() {
    int nvars = 0, d_time = -1, d_axis[3];
    nc_inq_nvars(id_, &nvars);
    nc_inq_dimid(id_, "time", &d_time);
    for (int a = 0; a < 3; ++a) nc_inq_dimid(id_, kAxisDim[a], &d_axis[a]);
    bool any_single = false, any_double = false;
    for (int v = 0; v < nvars; ++v) {
      char name[NC_MAX_NAME + 1];
      int nd = 0, dims[NC_MAX_VAR_DIMS];
      nc_type type = NC_NAT;
      nc_inq_var(id_, v, name, &type, &nd, dims, nullptr);
      if (nd <= 1) continue;  // coordinates
      if (nd != 4 || dims[0] != d_time || dims[1] != d_axis[2] || dims[2] != d_axis[1] ||
          dims[3] != d_axis[0])
        throw InputError(dimensionMismatch(name, nd, dims));
      if (type == NC_FLOAT)
        any_single = true;
      else if (type == NC_DOUBLE)
        any_double = true;
      else
        throw InputError(path_ + ": variable '" + name + "' must be float32 or float64");
      fields_.push_back(name);
    }
    if (fields_.empty()) throw InputError(path_ + ": no field variables over (time, x3, x2, x1)");
    single_ = any_single && !any_double;
  }

  /// The message for a variable whose dimensions are not (time, x3, x2, x1).
  std::string dimensionMismatch(const char* name, int nd, const int* dims) const {
    std::ostringstream os;
    os << path_ << ": variable '" << name << "' has " << nd << " dimension(s) (";
    for (int i = 0; i < nd; ++i) {
      char dn[NC_MAX_NAME + 1];
      std::size_t len = 0;
      nc_inq_dim(id_, dims[i], dn, &len);
      os << (i ? ", " : "") << dn << " = " << len;
    }
    os << "); expected (time = " << times_.size() << ", x3 = " << grid_.x[2].size()
       << ", x2 = " << grid_.x[1].size() << ", x1 = " << grid_.x[0].size() << ")";
    return os.str();
  }

  std::string path_;
  int id_ = -1;
  PlutoGrid grid_;
  std::vector<double> times_;
  std::vector<int> index_;
  std::vector<std::string> fields_;
  bool single_ = false;
  double rho0_ = 0.0;
  double t0_s_ = 0.0;  // code time unit [s]; 0 = not recorded
};

}  // namespace

std::unique_ptr<MhdSeries> openPlutoMhdSeries(const std::string& directory,
                                              const std::string& format) {
  return std::make_unique<PlutoMhdSeries>(directory, format);
}

std::unique_ptr<MhdSeries> openNetcdfMhdSeries(const std::string& path) {
  return std::make_unique<NetcdfMhdSeries>(path);
}

std::unique_ptr<MhdSeries> openMhdSeries(const std::string& path, const std::string& format) {
  std::error_code ec;  // a path that cannot be examined is reported by the PLUTO reader
  if (format == "netcdf" || (format == "auto" && std::filesystem::is_regular_file(path, ec)))
    return openNetcdfMhdSeries(path);
  return openPlutoMhdSeries(path, format);
}

namespace {

// Whether grid axis a (0-based) of `geometry` is an angle [rad]; the others are lengths in the
// PLUTO code unit. PLUTO axes: CYLINDRICAL (R, z, phi), POLAR (R, phi, z), SPHERICAL
// (r, theta, phi).
bool isAngleAxis(PlutoGeometry geometry, int a) {
  switch (geometry) {
    case PlutoGeometry::Cylindrical:
      return a == 2;
    case PlutoGeometry::Polar:
      return a == 1;
    case PlutoGeometry::Spherical:
      return a >= 1;
    default:
      return false;
  }
}

// Code-unit values are ratios q / q0 to PLUTO's units, so their UDUNITS units are "1"; the
// global attribute code_units names the q0.
constexpr const char* kCodeUnits =
    "values in PLUTO code units are q / q0 for the code unit q0 of the quantity, units \"1\" "
    "(dustflow's [mhd] reader: length R*, velocity v0 = (G M*/R*)^1/2, time t0 = R*/v0, density "
    "density_unit_kg_m3, pressure density_unit_kg_m3 v0^2); angles in rad";
constexpr const char* kCodeUnitComment = "PLUTO code units (global attribute code_units)";

struct MhdAxisVars {
  int dim, centre, left, right;
};

// Dimension x<a+1> with its cell centres (the CF coordinate variable, axis X, Y or Z) and the
// grid.out cell edges x<a+1>_left / x<a+1>_right.
MhdAxisVars defineMhdAxis(NetcdfFile& f, const PlutoGrid& g, int a) {
  const std::string x = "x" + std::to_string(a + 1);
  MhdAxisVars v{};
  v.dim = f.defineDim(x, g.x[a].size());
  v.centre = f.defineVar(x, NC_DOUBLE, {v.dim});
  v.left = f.defineVar(x + "_left", NC_DOUBLE, {v.dim});
  v.right = f.defineVar(x + "_right", NC_DOUBLE, {v.dim});
  const char* units = isAngleAxis(g.geometry, a) ? "rad" : "1";
  f.putTextAttribute(v.centre, "long_name",
                     "cell centre (mean of the edges) of grid.out axis " + x);
  f.putTextAttribute(v.centre, "axis", std::string(1, static_cast<char>('X' + a)));
  f.putTextAttribute(v.left, "long_name", "left cell edge of grid.out axis " + x);
  f.putTextAttribute(v.right, "long_name", "right cell edge of grid.out axis " + x);
  for (int id : {v.centre, v.left, v.right}) {
    f.putTextAttribute(id, "units", units);
    if (!isAngleAxis(g.geometry, a)) f.putTextAttribute(id, "comment", kCodeUnitComment);
  }
  return v;
}

}  // namespace

namespace {

/// The variables of the first snapshot, which every snapshot must share.
std::vector<std::string> commonVariables(const MhdSeries& series) {
  const std::vector<std::string> vars = series.variables(0);
  for (std::size_t k = 1; k < series.size(); ++k) {
    if (series.variables(k) != vars)
      throw InputError(series.where(k, vars.front()) +
                       ": the variables differ from the first snapshot's; a netCDF series holds "
                       "one set of variables");
  }
  return vars;
}

void putSeriesGlobals(NetcdfFile& f, const MhdSeries& series, double rho0_kg_m3,
                      const std::string& history) {
  const PlutoGrid& g = series.grid();
  f.putTextAttribute(NC_GLOBAL, "dustflow_format", kFormat);
  f.putTextAttribute(NC_GLOBAL, "title", "MHD snapshot series (docs/ttau_wind.md)");
  // pluto_geometry: CF-1.8 reserves `geometry` for a variable attribute (section 7.5).
  f.putTextAttribute(NC_GLOBAL, "pluto_geometry", toString(g.geometry));
  f.putIntAttribute(NC_GLOBAL, "dimensions", {g.dimensions});
  if (!g.version.empty()) f.putTextAttribute(NC_GLOBAL, "pluto_version", g.version);
  if (rho0_kg_m3 > 0.0) f.putDoubleAttribute(NC_GLOBAL, "density_unit_kg_m3", rho0_kg_m3);
  const double t0_s = series.recordedTimeUnit_s();
  if (t0_s > 0.0) f.putDoubleAttribute(NC_GLOBAL, "time_unit_s", t0_s);
  f.putTextAttribute(NC_GLOBAL, "Conventions", "CF-1.8");
  f.putTextAttribute(NC_GLOBAL, "code_units", kCodeUnits);
  f.putTextAttribute(NC_GLOBAL, "source",
                     sourceAttribute(std::string(kVersion) + " (git " + kGitSha + ")") +
                         ", from the PLUTO series " + series.source());
  if (!history.empty()) f.putTextAttribute(NC_GLOBAL, "history", history);
}

/// The time variables along the unlimited time dimension: `time` (elapsed days when the code
/// time unit is known, else code time), `code_time` (with a known unit) and `dump_index`.
struct SeriesTimeVars {
  int time = -1, code_time = -1, index = -1;
};

SeriesTimeVars defineSeriesTime(NetcdfFile& f, int d_time, bool t0_known) {
  SeriesTimeVars v;
  v.time = f.defineVar("time", NC_DOUBLE, {d_time});
  if (t0_known) {
    f.putTextAttribute(v.time, "standard_name", "time");
    f.putTextAttribute(v.time, "long_name", "snapshot time since the first PLUTO time t = 0");
    putTimeAttributes(f, v.time);
    f.putTextAttribute(v.time, "axis", "T");
    v.code_time = f.defineVar("code_time", NC_DOUBLE, {d_time});
    f.putTextAttribute(v.code_time, "long_name",
                       "snapshot time in PLUTO code units t / t0 (global attribute time_unit_s)");
    f.putTextAttribute(v.code_time, "units", "1");
  } else {  // not a CF time coordinate: no axis, no reference time
    f.putTextAttribute(v.time, "long_name",
                       "snapshot time in PLUTO code units t / t0 (t0 not recorded)");
    f.putTextAttribute(v.time, "units", "1");
    f.putTextAttribute(v.time, "comment", kCodeUnitComment);
  }
  v.index = f.defineVar("dump_index", NC_INT, {d_time});
  f.putTextAttribute(v.index, "long_name", "PLUTO dump number of the snapshot");
  f.putTextAttribute(v.index, "units", "1");
  return v;
}

/// One chunked, deflated variable per field over (time, x3, x2, x1), in code units.
std::vector<int> defineSeriesFields(NetcdfFile& f, const PlutoGrid& g,
                                    const std::vector<std::string>& vars, nc_type type, int d_time,
                                    const int* d_axis, const std::string& temp_path) {
  std::vector<int> ids;
  for (const auto& name : vars) {
    ids.push_back(f.defineVar(name, type, {d_time, d_axis[2], d_axis[1], d_axis[0]}));
    const std::size_t chunk[4] = {1, g.x[2].size(), g.x[1].size(), g.x[0].size()};
    checkNetcdf(nc_def_var_chunking(f.id(), ids.back(), NC_CHUNKED, chunk),
                "nc_def_var_chunking " + name, temp_path);
    f.defineDeflate(ids.back(), 1);
    f.putTextAttribute(ids.back(), "long_name", "PLUTO variable " + name);
    f.putTextAttribute(ids.back(), "units", "1");
    f.putTextAttribute(ids.back(), "comment", kCodeUnitComment);
  }
  return ids;
}

/// Snapshot k's fields at time index k (float32 or float64 as defined).
void putSeriesSnapshot(NetcdfFile& f, const MhdSeries& series, std::size_t k,
                       const std::vector<std::string>& vars, const std::vector<int>& ids,
                       nc_type type, std::vector<float>& buf, const std::string& temp_path) {
  const PlutoGrid& g = series.grid();
  const auto fields = series.read(k, vars);
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const std::size_t start[4] = {k, 0, 0, 0};
    const std::size_t count[4] = {1, g.x[2].size(), g.x[1].size(), g.x[0].size()};
    int st;
    if (type == NC_FLOAT) {
      for (std::size_t c = 0; c < g.cells(); ++c) buf[c] = static_cast<float>(fields[v][c]);
      st = nc_put_vara_float(f.id(), ids[v], start, count, buf.data());
    } else {
      st = nc_put_vara_double(f.id(), ids[v], start, count, fields[v].data());
    }
    checkNetcdf(st, "nc_put_vara " + vars[v], temp_path);
  }
}

}  // namespace

std::size_t writeMhdNetcdf(const std::string& path, const MhdSeries& series,
                           double density_unit_kg_m3, const std::string& history) {
  const PlutoGrid& g = series.grid();
  const std::vector<std::string> vars = commonVariables(series);
  const double rho0 =
      density_unit_kg_m3 > 0.0 ? density_unit_kg_m3 : series.recordedDensityUnit_kg_m3();
  AtomicOutput atomic(path);
  NetcdfFile f = NetcdfFile::create(atomic.tempPath());
  putSeriesGlobals(f, series, rho0, history);
  const int d_time = f.defineDim("time", 0);
  int d_axis[3];
  MhdAxisVars axes[3];
  for (int a = 0; a < 3; ++a) {
    axes[a] = defineMhdAxis(f, g, a);
    d_axis[a] = axes[a].dim;
  }
  const double t0_s = series.recordedTimeUnit_s();
  const SeriesTimeVars v_time = defineSeriesTime(f, d_time, t0_s > 0.0);
  const nc_type type = series.singlePrecision() ? NC_FLOAT : NC_DOUBLE;
  const std::vector<int> v_field =
      defineSeriesFields(f, g, vars, type, d_time, d_axis, atomic.tempPath());
  f.endDefine();
  for (int a = 0; a < 3; ++a) {
    f.putVar(axes[a].centre, g.x[a].centres());
    f.putVar(axes[a].left, g.x[a].left);
    f.putVar(axes[a].right, g.x[a].right);
  }
  std::vector<double> times;
  std::vector<int> index;
  std::vector<float> buf(g.cells());
  for (std::size_t k = 0; k < series.size(); ++k) {
    putSeriesSnapshot(f, series, k, vars, v_field, type, buf, atomic.tempPath());
    times.push_back(series.time(k));
    index.push_back(series.dumpIndex(k));
  }
  if (t0_s > 0.0) {
    f.putVar(v_time.code_time, times);
    for (double& t : times) t *= t0_s / 86400.0;  // code time -> elapsed days
  }
  f.putVar(v_time.time, times);
  f.putVar(v_time.index, index);
  f.close();
  atomic.commit();
  return series.size();
}

}  // namespace dustflow

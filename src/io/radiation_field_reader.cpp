// Radiation-pressure field files (docs/radiation_field.md): netCDF and ASCII table, read into
// dustflow's conventions (r/R_in, colatitude, f_θ along θ̂) and written by `dustflow radfield`.
#include "dustflow/io/radiation_field_reader.h"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "dustflow/core/input_error.h"
#include "dustflow/core/input_file.h"
#include "dustflow/core/units.h"
#include "dustflow/io/netcdf_file.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/io/netcdf_lock.h"

namespace dustflow {

namespace {

constexpr double kPi = constants::kPi;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError("radiation field file '" + path + "': " + what);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// Metadata common to both formats, before conversion.
struct RawMeta {
  std::string length_unit;       // "R_in", "R_star", "au", ...
  double r_in = std::nan("");    // R_in in the length unit (1 for R_in)
  std::string theta_unit;        // "radian" or "degree"
  std::string theta_convention;  // "colatitude" or "elevation"
};

enum class LengthUnit { RIn, Other };

LengthUnit parseLengthUnit(const std::string& path, const std::string& unit) {
  const std::string u = lower(trim(unit));
  if (u == "r_in" || u == "rin" || u == "1") return LengthUnit::RIn;
  if (u == "r_star" || u == "r*" || u == "rstar" || u == "au" || u == "m" || u == "km" ||
      u == "cm" || u == "r_sun" || u == "rsun")
    return LengthUnit::Other;
  fail(path, "unknown length unit '" + unit + "' (expected R_in, R_star, R_sun, au, m, km or cm)");
}

double thetaFactor(const std::string& path, const std::string& unit) {
  const std::string u = lower(trim(unit));
  if (u == "radian" || u == "radians" || u == "rad") return 1.0;
  if (u == "degree" || u == "degrees" || u == "deg" || u == "degrees_north") return kPi / 180.0;
  fail(path, "unknown theta unit '" + unit + "' (expected radian or degree)");
}

bool isElevation(const std::string& path, const std::string& conv) {
  const std::string c = lower(trim(conv));
  if (c == "colatitude" || c == "polar" || c == "polar_angle") return false;
  if (c == "elevation" || c == "latitude" || c == "elevation_above_midplane") return true;
  fail(path, "unknown theta_convention '" + conv + "' (expected colatitude or elevation)");
}

void checkFinite(const std::string& path, const std::string& name, const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k])) {
      std::ostringstream os;
      os << "variable '" << name << "' has a non-finite value (" << v[k] << ") at flat index " << k;
      fail(path, os.str());
    }
  }
}

/// Strictly monotonic (either direction). Returns +1 or -1.
int checkMonotonic(const std::string& path, const std::string& name, const std::vector<double>& v) {
  if (v.size() < 2) fail(path, "axis '" + name + "' needs at least 2 values");
  const int dir = v[1] > v[0] ? 1 : -1;
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (!(dir * (v[k] - v[k - 1]) > 0.0)) {
      std::ostringstream os;
      os << "axis '" << name << "' is not strictly monotonic at index " << k << " (" << v[k - 1]
         << ", " << v[k] << ")";
      fail(path, os.str());
    }
  }
  return dir;
}

/// Checks the spectral part of a band file (docs/radiation_field.md "Non-grey field") and
/// applies `reorder` to each band's [i_r][j_θ] slab of f_r_diff_band and f_theta_diff_band.
template <class Reorder>
void convertBands(const std::string& path, std::size_t nr, std::size_t nt, Reorder reorder,
                  RadiationFieldTable& t) {
  const bool any = !t.band_edges_um.empty() || !t.f_r_diff_band.empty() ||
                   !t.f_theta_diff_band.empty() || !t.medium_q_ext_band.empty();
  if (!any) return;
  const std::size_t nb = t.band_edges_um.size() < 2 ? 0 : t.band_edges_um.size() - 1;
  if (nb == 0) fail(path, "band data without band_edges (expected n_band + 1 >= 2 edges)");
  checkFinite(path, "band_edges", t.band_edges_um);
  for (std::size_t k = 0; k < t.band_edges_um.size(); ++k) {
    if (!(t.band_edges_um[k] > 0.0) || (k > 0 && !(t.band_edges_um[k] > t.band_edges_um[k - 1])))
      fail(path, "variable 'band_edges' must be positive and strictly increasing (at index " +
                     std::to_string(k) + ")");
  }
  auto need = [&](const std::string& name, const std::vector<double>& v, std::size_t size) {
    if (v.size() != size) {
      fail(path, "variable '" + name + "' has " + std::to_string(v.size()) + " values, expected " +
                     std::to_string(size) + " (n_band = " + std::to_string(nb) + ")");
    }
    checkFinite(path, name, v);
  };
  need("f_r_diff_band", t.f_r_diff_band, nb * nr * nt);
  need("f_theta_diff_band", t.f_theta_diff_band, nb * nr * nt);
  need("medium_q_ext_band", t.medium_q_ext_band, nb);
  for (double q : t.medium_q_ext_band)
    if (!(q > 0.0)) fail(path, "variable 'medium_q_ext_band' must be positive");
  if (!(std::isfinite(t.medium_q_ext_star) && t.medium_q_ext_star > 0.0))
    fail(path, "band file without a positive global attribute 'medium_q_ext_star'");
  if (!(std::isfinite(t.star_temperature_k) && t.star_temperature_k > 0.0))
    fail(path, "band file without a positive global attribute 'star_temperature_k'");
  for (int which = 0; which < 2; ++which) {
    std::vector<double>& all = which == 0 ? t.f_r_diff_band : t.f_theta_diff_band;
    for (std::size_t b = 0; b < nb; ++b) {
      std::vector<double> slab(all.begin() + b * nr * nt, all.begin() + (b + 1) * nr * nt);
      reorder(slab, which == 1);
      std::copy(slab.begin(), slab.end(), all.begin() + b * nr * nt);
    }
  }
}

/// Checks the optional multi-species part (positive distinct radii [μm], finite values, T >= 0 K,
/// dust >= 0) and applies `reorder` to each species' [i_r][j_θ] slab.
template <class Reorder>
void convertSpecies(const std::string& path, std::size_t nr, std::size_t nt, Reorder reorder,
                    RadiationFieldTable& t) {
  const std::size_t ns = t.nSpecies();
  if (ns == 0 && t.species_temperature_k.empty() && t.species_dust.empty()) return;
  if (ns == 0) fail(path, "species data without the variable 'species_radius_um'");
  checkFinite(path, "species_radius_um", t.species_radius_um);
  std::vector<double> sorted = t.species_radius_um;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < ns; ++k)
    if (!(sorted[k] > 0.0) || (k > 0 && sorted[k] == sorted[k - 1]))
      fail(path, "variable 'species_radius_um' must hold positive, distinct radii [um]");
  for (auto [name, v] : {std::pair{"species_temperature", &t.species_temperature_k},
                         std::pair{"species_dust", &t.species_dust},
                         std::pair{"species_presence", &t.species_presence}}) {
    if (v->empty()) continue;
    if (v->size() != ns * nr * nt)
      fail(path, std::string("variable '") + name + "' has " + std::to_string(v->size()) +
                     " values, expected n_species * n_r * n_theta");
    checkFinite(path, name, *v);
    for (double x : *v)
      if (x < 0.0) fail(path, std::string("variable '") + name + "' has a negative value");
    for (std::size_t k = 0; k < ns; ++k) {
      std::vector<double> slab(v->begin() + k * nr * nt, v->begin() + (k + 1) * nr * nt);
      reorder(slab);
      std::copy(slab.begin(), slab.end(), v->begin() + k * nr * nt);
    }
  }
}

/// The field's R_in in its length unit (1 when lengths are in R_in); the three metadata items
/// are required.
double rimInFileUnits(const std::string& path, const RawMeta& meta) {
  if (meta.length_unit.empty())
    fail(path, "missing metadata: length unit (r:units or length_unit)");
  if (meta.theta_unit.empty())
    fail(path, "missing metadata: theta unit (theta:units or theta_unit)");
  if (meta.theta_convention.empty())
    fail(path, "missing metadata: theta_convention (colatitude or elevation)");
  if (parseLengthUnit(path, meta.length_unit) == LengthUnit::Other) {
    if (!(std::isfinite(meta.r_in) && meta.r_in > 0.0)) {
      fail(path,
           "lengths are in '" + meta.length_unit +
               "': the metadata r_in (the field's inner rim radius in that unit) is required");
    }
    return meta.r_in;
  }
  if (std::isfinite(meta.r_in) && std::abs(meta.r_in - 1.0) > 1e-12)
    fail(path, "lengths are in R_in but r_in is not 1");
  return 1.0;
}

/// θ [rad, colatitude] in place from the stored unit and convention, with the warning of a
/// degree label on values that all fit in [0, π].
void convertTheta(const std::string& path, const RawMeta& meta, RadiationFieldTable& t) {
  const double tf = thetaFactor(path, meta.theta_unit);
  const bool elev = isElevation(path, meta.theta_convention);
  t.warnings.clear();
  if (tf != 1.0) {
    double span = 0.0;
    for (double v : t.theta) span = std::max(span, std::abs(v));
    if (t.theta.size() > 2 && span <= kPi + 1e-9)
      t.warnings.push_back(
          path + ": theta is labelled degree but all its values lie within 0-" +
          std::to_string(span) +
          ": they look like radians (the table then covers less than 3.2 degrees)");
  }
  for (double& v : t.theta) {
    v *= tf;
    if (elev) v = 0.5 * kPi - v;  // elevation above the midplane -> colatitude
    if (v < -1e-9 || v > kPi + 1e-9)
      fail(path, "theta outside [0, 180] degrees (colatitude) after conversion");
    v = std::clamp(v, 0.0, kPi);
  }
}

using FieldList = std::vector<std::pair<std::string, std::vector<double>*>>;

/// Every stored variable has n_r × n_θ finite values; f_r and f_θ are required, τ ≥ 0.
void checkFieldValues(const std::string& path, const FieldList& fields,
                      const RadiationFieldTable& t) {
  const std::size_t nr = t.r.size(), nt = t.theta.size();
  for (const auto& [name, vec] : fields) {
    if (vec->empty()) continue;
    if (vec->size() != nr * nt) {
      std::ostringstream os;
      os << "variable '" << name << "' has " << vec->size()
         << " values, expected n_r * n_theta = " << nr << " * " << nt;
      fail(path, os.str());
    }
    checkFinite(path, name, *vec);
  }
  if (t.f_r.empty() || t.f_theta.empty()) fail(path, "f_r and f_theta are required");
  for (double v : t.tau)
    if (v < 0.0) fail(path, "variable 'tau' has a negative value");
  for (double v : t.temperature_k)
    if (v < 0.0) fail(path, "variable 'temperature' has a negative value; expected kelvin >= 0");
}

/// Converts a table read with raw axes and values (row-major [i_r][j_θ] of the stored axes) to
/// dustflow's conventions in place: r in R_in, θ the colatitude in radians, both increasing.
void convert(const std::string& path, const RawMeta& meta, RadiationFieldTable& t) {
  const double r_in = rimInFileUnits(path, meta);
  checkFinite(path, "r", t.r);
  checkFinite(path, "theta", t.theta);
  const int dir_r = checkMonotonic(path, "r", t.r);
  const int dir_t = checkMonotonic(path, "theta", t.theta);
  for (double& v : t.r) {
    if (!(v > 0.0)) fail(path, "axis 'r' must be positive");
    v /= r_in;
  }
  convertTheta(path, meta, t);
  const bool elev = isElevation(path, meta.theta_convention);
  const FieldList fields = {
      {"f_r", &t.f_r}, {"f_theta", &t.f_theta}, {"tau", &t.tau}, {"temperature", &t.temperature_k}};
  checkFieldValues(path, fields, t);
  // Reorder to increasing r and increasing colatitude. In the elevation convention the stored
  // component is along the unit vector of increasing elevation, which is -θ̂.
  const std::size_t nr = t.r.size(), nt = t.theta.size();
  const bool flip_t = !(elev ? dir_t < 0 : dir_t > 0), flip_r = dir_r < 0;
  auto reorder = [&](std::vector<double>& v, double sign) {
    if (v.empty()) return;
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = 0; j < nt; ++j)
        out[i * nt + j] = sign * v[(flip_r ? nr - 1 - i : i) * nt + (flip_t ? nt - 1 - j : j)];
    v.swap(out);
  };
  for (const auto& [name, vec] : fields) reorder(*vec, (name == "f_theta" && elev) ? -1.0 : 1.0);
  convertBands(
      path, nr, nt,
      [&](std::vector<double>& slab, bool is_theta) {
        reorder(slab, (is_theta && elev) ? -1.0 : 1.0);
      },
      t);
  convertSpecies(path, nr, nt, [&](std::vector<double>& slab) { reorder(slab, 1.0); }, t);
  if (flip_r) std::reverse(t.r.begin(), t.r.end());
  if (flip_t) std::reverse(t.theta.begin(), t.theta.end());
}

// --- netCDF -----------------------------------------------------------------------------------

class NcIn {
 public:
  explicit NcIn(const std::string& path) : path_(path) {
    const std::string cut = netcdfTruncation(path);
    if (!cut.empty()) fail(path, cut + "; expected the whole file (was it copied in full?)");
    const int st = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (st != NC_NOERR) fail(path, std::string("cannot open as netCDF: ") + nc_strerror(st));
    try {
      checkNetcdfWhole(path, id_);
      checkNetcdfDigest(path, id_);
    } catch (...) {
      nc_close(id_);
      throw;
    }
  }
  ~NcIn() { nc_close(id_); }
  NcIn(const NcIn&) = delete;
  NcIn& operator=(const NcIn&) = delete;

  bool hasVar(const std::string& name) const {
    int v;
    return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR;
  }
  std::vector<std::string> dims(const std::string& name) const {
    int v = varId(name), nd = 0, ids[NC_MAX_VAR_DIMS];
    nc_inq_var(id_, v, nullptr, nullptr, &nd, ids, nullptr);
    std::vector<std::string> out;
    for (int k = 0; k < nd; ++k) {
      char buf[NC_MAX_NAME + 1];
      nc_inq_dimname(id_, ids[k], buf);
      out.emplace_back(buf);
    }
    return out;
  }
  std::vector<double> read(const std::string& name) const {
    const int v = varId(name);
    std::size_t n = 1;
    int nd = 0, ids[NC_MAX_VAR_DIMS];
    nc_inq_var(id_, v, nullptr, nullptr, &nd, ids, nullptr);
    for (int k = 0; k < nd; ++k) {
      std::size_t len = 0;
      nc_inq_dimlen(id_, ids[k], &len);
      n *= len;
    }
    std::vector<double> out(n);
    if (n) {
      const int st = nc_get_var_double(id_, v, out.data());
      if (st != NC_NOERR) fail(path_, "cannot read variable '" + name + "': " + nc_strerror(st));
    }
    // Fill values count as missing data.
    double fill = 0.0;
    if (nc_get_att_double(id_, v, "_FillValue", &fill) == NC_NOERR) {
      for (double& x : out)
        if (x == fill) x = std::numeric_limits<double>::quiet_NaN();
    }
    return out;
  }
  std::string text(const std::string& var, const std::string& att) const {
    const int v = var.empty() ? NC_GLOBAL : varIdOr(var);
    if (v == -2) return "";
    std::size_t len = 0;
    nc_type type;
    if (nc_inq_att(id_, v, att.c_str(), &type, &len) != NC_NOERR || type != NC_CHAR) return "";
    std::string s(len, '\0');
    nc_get_att_text(id_, v, att.c_str(), s.data());
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  double number(const std::string& var, const std::string& att) const {
    const int v = var.empty() ? NC_GLOBAL : varIdOr(var);
    double x = std::nan("");
    if (v == -2 || nc_get_att_double(id_, v, att.c_str(), &x) != NC_NOERR) return std::nan("");
    return x;
  }

 private:
  int varId(const std::string& name) const {
    int v = -1;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR)
      fail(path_, "missing variable '" + name + "'");
    return v;
  }
  int varIdOr(const std::string& name) const {
    int v = -1;
    return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR ? v : -2;
  }
  std::string path_;
  int id_ = -1;
};

/// [b][j_θ][i_r] slabs (format "radiation_field 2") to dustflow's [b][i_r][j_θ], in place.
void bandsToRadiusMajor(std::vector<double>& v, std::size_t nr, std::size_t nt) {
  if (nr * nt == 0 || v.size() % (nr * nt) != 0) return;  // the size check names the file
  std::vector<double> out(v.size());
  for (std::size_t b = 0; b < v.size() / (nr * nt); ++b)
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = 0; j < nt; ++j) out[(b * nr + i) * nt + j] = v[(b * nt + j) * nr + i];
  v.swap(out);
}

/// The optional spectral part: band_edges(band_edge), f_r_diff_band / f_theta_diff_band
/// (band, theta, r) or, before format "radiation_field 2", (band, r, theta),
/// medium_q_ext_band(band), global medium_q_ext_star and star_temperature_k.
void readBands(const std::string& path, const NcIn& nc, RadiationFieldTable& t) {
  const bool any = nc.hasVar("band_edges") || nc.hasVar("f_r_diff_band") ||
                   nc.hasVar("f_theta_diff_band") || nc.hasVar("medium_q_ext_band");
  if (!any) return;
  for (const char* v : {"band_edges", "f_r_diff_band", "f_theta_diff_band", "medium_q_ext_band"})
    if (!nc.hasVar(v)) fail(path, std::string("band file: missing variable '") + v + "'");
  if (nc.dims("band_edges") != std::vector<std::string>{"band_edge"})
    fail(path, "variable 'band_edges' must have the dimension (band_edge)");
  if (nc.dims("medium_q_ext_band") != std::vector<std::string>{"band"})
    fail(path, "variable 'medium_q_ext_band' must have the dimension (band)");
  bool theta_major = false;
  for (const char* v : {"f_r_diff_band", "f_theta_diff_band"}) {
    const std::vector<std::string> d = nc.dims(v);
    theta_major = d == std::vector<std::string>{"band", "theta", "r"};
    if (!theta_major && d != std::vector<std::string>{"band", "r", "theta"})
      fail(path, std::string("variable '") + v +
                     "' must have the dimensions (band, theta, r) or (band, r, theta)");
  }
  if (nc.dims("f_r_diff_band") != nc.dims("f_theta_diff_band"))
    fail(path, "f_r_diff_band and f_theta_diff_band must have the same dimension order");
  t.band_edges_um = nc.read("band_edges");
  t.f_r_diff_band = nc.read("f_r_diff_band");
  t.f_theta_diff_band = nc.read("f_theta_diff_band");
  if (theta_major) {
    bandsToRadiusMajor(t.f_r_diff_band, t.r.size(), t.theta.size());
    bandsToRadiusMajor(t.f_theta_diff_band, t.r.size(), t.theta.size());
  }
  t.medium_q_ext_band = nc.read("medium_q_ext_band");
  t.medium_q_ext_star = nc.number("", "medium_q_ext_star");
  t.star_temperature_k = nc.number("", "star_temperature_k");
  const std::string a = nc.text("", "medium_grain_radius_um");
  if (!a.empty()) t.attributes["medium_grain_radius_um"] = a;
}

/// The optional multi-species part: species_radius_um(species) [um] and, each optional,
/// species_temperature and species_dust (species, theta, r) or (species, r, theta).
void readSpecies(const std::string& path, const NcIn& nc, RadiationFieldTable& t) {
  if (!nc.hasVar("species_radius_um")) {
    if (nc.hasVar("species_temperature") || nc.hasVar("species_dust"))
      fail(path, "species data without the variable 'species_radius_um'");
    return;
  }
  if (nc.dims("species_radius_um") != std::vector<std::string>{"species"})
    fail(path, "variable 'species_radius_um' must have the dimension (species)");
  t.species_radius_um = nc.read("species_radius_um");
  for (auto [name, out] : {std::pair{"species_temperature", &t.species_temperature_k},
                           std::pair{"species_dust", &t.species_dust},
                           std::pair{"species_presence", &t.species_presence}}) {
    if (!nc.hasVar(name)) continue;
    const std::vector<std::string> d = nc.dims(name);
    const bool theta_major = d == std::vector<std::string>{"species", "theta", "r"};
    if (!theta_major && d != std::vector<std::string>{"species", "r", "theta"})
      fail(path, std::string("variable '") + name +
                     "' must have the dimensions (species, r, theta) or (species, theta, r)");
    *out = nc.read(name);
    if (theta_major) bandsToRadiusMajor(*out, t.r.size(), t.theta.size());
  }
  // A mixture field of dustflow radfield also names its species and their τ shares.
  if (nc.hasVar("species_tau_share")) t.species_tau_share = nc.read("species_tau_share");
  std::istringstream labels(nc.text("", "species_labels"));
  for (std::string l; labels >> l;) t.species_label.push_back(l);
  if ((!t.species_tau_share.empty() && t.species_tau_share.size() != t.species_radius_um.size()) ||
      (!t.species_label.empty() && t.species_label.size() != t.species_radius_um.size()))
    fail(path, "species_tau_share and the species_labels attribute must have one entry per "
               "species");
}

RadiationFieldTable readNetcdf(const std::string& path) {
  NcIn nc(path);
  for (const char* v : {"r", "theta", "f_r", "f_theta"}) {
    if (!nc.hasVar(v)) {
      fail(path,
           std::string("missing variable '") + v +
               "' (expected coordinate variables r, theta and f_r(r, theta), f_theta(r, theta))");
    }
  }
  RawMeta meta;
  // dustflow writes r:units as R_in in metres (UDUNITS) and names the unit in r:unit_name.
  meta.length_unit = nc.text("r", "unit_name");
  if (meta.length_unit.empty()) meta.length_unit = nc.text("r", "units");
  if (meta.length_unit.empty()) meta.length_unit = nc.text("", "length_unit");
  meta.r_in = nc.number("", "r_in");
  if (!std::isfinite(meta.r_in)) meta.r_in = nc.number("r", "r_in");
  meta.theta_unit = nc.text("theta", "units");
  meta.theta_convention = nc.text("", "theta_convention");
  if (meta.theta_convention.empty()) meta.theta_convention = nc.text("theta", "convention");
  RadiationFieldTable t;
  t.r = nc.read("r");
  t.theta = nc.read("theta");
  if (nc.dims("r") != std::vector<std::string>{"r"} ||
      nc.dims("theta") != std::vector<std::string>{"theta"}) {
    fail(path,
         "coordinate variables r(r) and theta(theta) must be one-dimensional on their own "
         "dimensions");
  }
  auto read2d = [&](const std::string& name, std::vector<double>& out) {
    const auto d = nc.dims(name);
    if (d.size() != 2 || !((d[0] == "r" && d[1] == "theta") || (d[0] == "theta" && d[1] == "r"))) {
      fail(path, "variable '" + name + "' must have dimensions (r, theta) or (theta, r)");
    }
    std::vector<double> v = nc.read(name);
    if (d[0] == "theta" && v.size() == t.r.size() * t.theta.size()) {  // transpose to [r][theta]
      std::vector<double> tr(v.size());
      const std::size_t nr = t.r.size(), nt = t.theta.size();
      for (std::size_t i = 0; i < nr; ++i)
        for (std::size_t j = 0; j < nt; ++j) tr[i * nt + j] = v[j * nr + i];
      v.swap(tr);
    }
    out = std::move(v);
  };
  read2d("f_r", t.f_r);
  read2d("f_theta", t.f_theta);
  if (nc.hasVar("tau")) read2d("tau", t.tau);
  if (nc.hasVar("temperature")) read2d("temperature", t.temperature_k);
  readBands(path, nc, t);
  readSpecies(path, nc, t);
  for (const char* a :
       {"title", "source", "history", "method", "band_mean", "medium_optical_constants"}) {
    const std::string v = nc.text("", a);
    if (!v.empty()) t.attributes[a] = v;
  }
  convert(path, meta, t);
  return t;
}

// --- ASCII table ------------------------------------------------------------------------------

/// The lines of an ASCII field table: its `# key = value` metadata, its column names and its rows
/// (with their line numbers).
struct AsciiRows {
  std::map<std::string, std::string> meta;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> row_line;
};

/// A `# key = value` line; `# columns = ...` also names the columns (once, before the data).
void asciiHeaderLine(const std::string& path, const std::string& tl, int line_no, AsciiRows& a) {
  const std::string body = trim(tl.substr(1));
  const auto eq = body.find('=');
  if (eq == std::string::npos) return;  // a plain comment
  const std::string key = lower(trim(body.substr(0, eq)));
  const std::string value = trim(body.substr(eq + 1));
  a.meta[key] = value;
  if (key != "columns") return;
  if (!a.rows.empty())
    fail(path, "line " + std::to_string(line_no) +
                   ": a '# columns = ...' line after data rows; expected one before the data");
  std::string v = value;
  std::replace(v.begin(), v.end(), ',', ' ');
  std::istringstream cs(v);
  a.columns.clear();
  for (std::string c; cs >> c;) a.columns.push_back(lower(c));
}

/// One data row: finite numbers, as many as the header's columns.
std::vector<double> asciiDataRow(const std::string& path, const std::string& tl, int line_no,
                                 std::size_t n_columns) {
  const std::string at = "line " + std::to_string(line_no) + ": ";
  if (n_columns == 0) fail(path, at + "data before the '# columns = ...' header line");
  std::istringstream ls(tl);
  std::vector<double> vals;
  for (std::string tok; ls >> tok;) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') fail(path, at + "'" + tok + "' is not a number");
    if (!std::isfinite(v)) fail(path, at + "non-finite value '" + tok + "'");
    vals.push_back(v);
  }
  if (vals.size() != n_columns) {
    fail(path, at + std::to_string(vals.size()) + " values, but the header names " +
                   std::to_string(n_columns) + " columns");
  }
  return vals;
}

AsciiRows scanAscii(const std::string& path, std::istream& in) {
  AsciiRows a;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string tl = trim(line);
    if (tl.empty()) continue;
    if (tl[0] == '#') {
      asciiHeaderLine(path, tl, line_no, a);
      continue;
    }
    a.rows.push_back(asciiDataRow(path, tl, line_no, a.columns.size()));
    a.row_line.push_back(line_no);
  }
  if (a.columns.empty()) fail(path, "no '# columns = r theta f_r f_theta ...' header line");
  return a;
}

/// Column positions; -1 for an absent optional one (tau, temperature).
struct AsciiColumns {
  int r, theta, f_r, f_theta, tau, temperature;
};

AsciiColumns asciiColumns(const std::string& path, const std::vector<std::string>& columns) {
  for (const auto& c : columns) {
    if (c != "r" && c != "theta" && c != "f_r" && c != "f_theta" && c != "tau" &&
        c != "temperature")
      fail(path, "unknown column '" + c + "' (known: r theta f_r f_theta tau temperature)");
  }
  auto col = [&](const std::string& name, bool required) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) {
      if (required) fail(path, "missing column '" + name + "' (required: r theta f_r f_theta)");
      return -1;
    }
    return static_cast<int>(it - columns.begin());
  };
  return {col("r", true),       col("theta", true), col("f_r", true),
          col("f_theta", true), col("tau", false),  col("temperature", false)};
}

/// The rows as a complete (r, θ) grid: θ fastest (r-major) or r fastest (θ-major).
struct AsciiGrid {
  bool r_major;
  std::size_t n_fast;
  std::vector<double> fast, slow;  // the two axes
};

AsciiGrid asciiGrid(const std::string& path, const AsciiRows& a, const AsciiColumns& c) {
  const auto& rows = a.rows;
  if (rows.size() < 4) fail(path, "fewer than 4 data rows (a 2 x 2 grid at least)");
  AsciiGrid g;
  g.r_major = rows[1][c.r] == rows[0][c.r];
  const int fast = g.r_major ? c.theta : c.r, slow = g.r_major ? c.r : c.theta;
  g.n_fast = 1;
  while (g.n_fast < rows.size() && rows[g.n_fast][slow] == rows[0][slow]) ++g.n_fast;
  if (g.n_fast < 2 || rows.size() % g.n_fast != 0) {
    fail(path, "the rows do not form a complete (r, theta) grid (" + std::to_string(rows.size()) +
                   " rows, " + std::to_string(g.n_fast) + " per block)");
  }
  const std::size_t n_slow = rows.size() / g.n_fast;
  for (std::size_t k = 0; k < g.n_fast; ++k) g.fast.push_back(rows[k][fast]);
  for (std::size_t k = 0; k < n_slow; ++k) g.slow.push_back(rows[k * g.n_fast][slow]);
  auto same = [](double x, double y) {
    return std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)});
  };
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!same(rows[k][fast], g.fast[k % g.n_fast]) || !same(rows[k][slow], g.slow[k / g.n_fast])) {
      fail(path, "line " + std::to_string(a.row_line[k]) +
                     ": the rows do not form a complete (r, theta) grid in a consistent order");
    }
  }
  return g;
}

/// The file's metadata lines as RawMeta, and its title, source and method as attributes.
RawMeta asciiMeta(const std::string& path, std::map<std::string, std::string> m,
                  RadiationFieldTable& t) {
  RawMeta meta;
  meta.length_unit = m.count("length_unit") ? m["length_unit"] : "";
  if (m.count("r_in")) {
    char* end = nullptr;
    meta.r_in = std::strtod(m["r_in"].c_str(), &end);
    if (end == m["r_in"].c_str()) fail(path, "r_in = '" + m["r_in"] + "' is not a number");
  }
  meta.theta_unit = m.count("theta_unit") ? m["theta_unit"] : "";
  meta.theta_convention = m.count("theta_convention") ? m["theta_convention"] : "";
  for (const char* key : {"title", "source", "method"})
    if (m.count(key)) t.attributes[key] = m[key];
  return meta;
}

RadiationFieldTable readAscii(const std::string& path, std::istream& in) {
  const AsciiRows a = scanAscii(path, in);
  const AsciiColumns c = asciiColumns(path, a.columns);
  const AsciiGrid g = asciiGrid(path, a, c);
  RadiationFieldTable t;
  t.r = g.r_major ? g.slow : g.fast;
  t.theta = g.r_major ? g.fast : g.slow;
  const std::size_t nt = t.theta.size();
  auto fill = [&](int col, std::vector<double>& out) {
    if (col < 0) return;
    out.assign(t.r.size() * nt, 0.0);
    for (std::size_t k = 0; k < a.rows.size(); ++k) {
      const std::size_t i = g.r_major ? k / g.n_fast : k % g.n_fast;
      const std::size_t j = g.r_major ? k % g.n_fast : k / g.n_fast;
      out[i * nt + j] = a.rows[k][col];
    }
  };
  fill(c.f_r, t.f_r);
  fill(c.f_theta, t.f_theta);
  fill(c.tau, t.tau);
  fill(c.temperature, t.temperature_k);
  convert(path, asciiMeta(path, a.meta, t), t);
  return t;
}

bool looksLikeNetcdf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[4] = {0, 0, 0, 0};
  in.read(sig, 4);
  if (in.gcount() < 4) return false;
  if (sig[0] == 'C' && sig[1] == 'D' && sig[2] == 'F') return true;
  return static_cast<unsigned char>(sig[0]) == 0x89 && sig[1] == 'H' && sig[2] == 'D' &&
         sig[3] == 'F';
}

const char* kFThetaLongName =
    "scaled radiation pressure vector, theta component, along theta-hat: positive toward the "
    "midplane in the upper hemisphere (P3 eq. 3)";

}  // namespace

RadiationFieldTable readRadiationFieldTable(const std::string& path) {
  requireRegularFile(path, "a radiation-field file (netCDF or table)");
  std::ifstream probe(path);
  if (!probe) fail(path, "cannot open the file (is it readable?)");
  probe.close();
  if (looksLikeNetcdf(path)) {
    const NetcdfLock lock;  // the whole read: the library is not thread-safe
    return readNetcdf(path);
  }
  std::istringstream in(readInputFile(path, "a radiation-field table", kMaxTextInputBytes));
  return readAscii(path, in);
}

namespace {

// The netCDF layout written: version 2 stores the fields on (theta, r) and (band, theta, r),
// CF-1.8 section 2.4's T, Z, Y, X order; version 1 (the shipped inputs/herbig_ae_rim_field*.nc)
// stored (r, theta) and (band, r, theta). The reader takes both.
constexpr const char* kRadiationFieldFormat = "radiation_field 2";
constexpr const char* kGreyTemperatureLongName = "dust temperature in grey radiative equilibrium";
constexpr const char* kBandTemperatureLongName =
    "dust temperature of the medium grain in multi-band radiative equilibrium";

/// [b][i_r][j_θ] slabs (dustflow's order) as [b][j_θ][i_r] (the order written).
std::vector<double> thetaMajor(const std::vector<double>& v, std::size_t nr, std::size_t nt) {
  std::vector<double> out(v.size());
  for (std::size_t b = 0; b < v.size() / (nr * nt); ++b)
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = 0; j < nt; ++j) out[(b * nt + j) * nr + i] = v[(b * nr + i) * nt + j];
  return out;
}

// r is stored in R_in; its UDUNITS units are R_in in metres when known, else "1" (a ratio).
void putRadiusUnits(NetcdfFile& nc, int var_id, double r_in_m) {
  std::string units = "1";
  if (std::isfinite(r_in_m) && r_in_m > 0.0) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.12g m", r_in_m);
    units = buffer;
  }
  nc.putTextAttribute(var_id, "units", units);
  nc.putTextAttribute(var_id, "unit_name", "R_in");
}

}  // namespace

namespace {

/// Defines the double variable `name` on `dims` with its long_name and units attributes.
int defineDescribed(NetcdfFile& nc, const std::string& name, const std::vector<int>& dims,
                    const std::string& long_name, const std::string& units) {
  const int id = nc.defineVar(name, NC_DOUBLE, dims);
  nc.putTextAttribute(id, "long_name", long_name);
  nc.putTextAttribute(id, "units", units);
  return id;
}

/// The coordinate variables r [R_in, with its metre scale] and θ [rad, colatitude].
std::pair<int, int> defineFieldAxes(NetcdfFile& nc, const RadiationFieldTable& t, int dr, int dt) {
  const int vr = nc.defineVar("r", NC_DOUBLE, {dr});
  const int vt = nc.defineVar("theta", NC_DOUBLE, {dt});
  putRadiusUnits(nc, vr, t.r_in_m);
  nc.putTextAttribute(vr, "long_name",
                      "spherical radius in units of the field's inner rim radius R_in");
  nc.putTextAttribute(vr, "axis", "X");
  nc.putTextAttribute(vt, "units", "radian");
  nc.putTextAttribute(vt, "axis", "Y");
  nc.putTextAttribute(vt, "long_name",
                      "colatitude: polar angle from the +z axis (90 degrees = midplane)");
  nc.putTextAttribute(vt, "convention", "colatitude");
  return {vr, vt};
}

using FieldVars = std::vector<std::pair<int, const std::vector<double>*>>;

/// f_r, f_θ and, where the table has them, τ and the temperature [K] on (θ, r): CF-1.8 §2.4
/// order (format "radiation_field 2"; version 1 stored (r, θ)).
FieldVars defineFieldValues(NetcdfFile& nc, const RadiationFieldTable& t, int dr, int dt) {
  struct V {
    const char* name;
    const std::vector<double>* data;
    const char* long_name;
    const char* units;
  };
  const V vars[] = {
      {"f_r", &t.f_r, "scaled radiation pressure vector, radial component (P3 eq. 3)", "1"},
      {"f_theta", &t.f_theta, kFThetaLongName, "1"},
      {"tau", &t.tau, "radial visual optical depth from the star (stellar part exp(-tau))", "1"},
      {"temperature", &t.temperature_k,
       t.nBands() > 0 ? kBandTemperatureLongName : kGreyTemperatureLongName, "K"}};
  FieldVars ids;
  for (const V& v : vars) {
    if (v.data->empty()) continue;
    if (v.data->size() != t.nR() * t.nTheta())
      throw std::invalid_argument(std::string("writeRadiationFieldNetcdf: bad size of ") + v.name);
    const int id = defineDescribed(nc, v.name, {dt, dr}, v.long_name, v.units);
    ids.push_back({id, v.data});
  }
  return ids;
}

/// The band variables of a multi-band field (edges [μm], band diffuse fluxes, the medium's
/// band Q_ext): their ids edges, f_r, f_θ, Q in that order.
std::array<int, 4> defineFieldBands(NetcdfFile& nc, const RadiationFieldTable& t, int dr, int dt) {
  const std::size_t nb = t.nBands();
  if (t.f_r_diff_band.size() != nb * t.nR() * t.nTheta() ||
      t.f_theta_diff_band.size() != nb * t.nR() * t.nTheta() || t.medium_q_ext_band.size() != nb)
    throw std::invalid_argument("writeRadiationFieldNetcdf: bad size of the band arrays");
  const int db = nc.defineDim("band", nb), de = nc.defineDim("band_edge", nb + 1);
  const int v_edges = nc.defineVar("band_edges", NC_DOUBLE, {de});
  nc.putTextAttribute(v_edges, "units", "um");
  nc.putTextAttribute(v_edges, "long_name", "wavelength band edges");
  const int v_fr = defineDescribed(
      nc, "f_r_diff_band", {db, dt, dr},
      "band diffuse flux, radial component: F_diff,b r^2/pi in units of the star's total "
      "unattenuated flux at r (sum over bands = diffuse f of a grey grain)",
      "1");
  const int v_ft = defineDescribed(
      nc, "f_theta_diff_band", {db, dt, dr},
      "band diffuse flux, theta component (along theta-hat), as f_r_diff_band", "1");
  const int v_q = defineDescribed(
      nc, "medium_q_ext_band", {db},
      "medium grain's Q_ext averaged uniformly in ln(lambda) over the band", "1");
  for (int id : {v_fr, v_ft}) nc.defineDeflate(id, 4);
  nc.putDoubleAttribute(NC_GLOBAL, "medium_q_ext_star", t.medium_q_ext_star);
  nc.putDoubleAttribute(NC_GLOBAL, "star_temperature_k", t.star_temperature_k);
  nc.putTextAttribute(NC_GLOBAL, "band_mean", "uniform in ln(lambda)");
  return {v_edges, v_fr, v_ft, v_q};
}

/// Writes [k][i_r][j_θ] slabs as the variable `id` of dimensions (k, θ, r).
void putSlabs(NetcdfFile& nc, int id, const std::vector<double>& data,
              const RadiationFieldTable& t, const char* what) {
  const std::vector<double> stored = thetaMajor(data, t.nR(), t.nTheta());
  const int st = nc_put_var_double(nc.id(), id, stored.data());
  if (st != NC_NOERR)
    throw std::runtime_error(std::string("nc_put_var_double(") + what + ") failed: " +
                             std::string(nc_strerror(st)));
}

/// The species variables of a mixture field: radius [μm], τ share, temperature [K] and dust
/// density relative to D of P3 eq. 1 on (species, θ, r); ids in that order.
std::array<int, 5> defineFieldSpecies(NetcdfFile& nc, const RadiationFieldTable& t, int dr,
                                      int dt) {
  const std::size_t ns = t.nSpecies(), nk = t.nR() * t.nTheta();
  if (t.species_label.size() != ns || t.species_tau_share.size() != ns ||
      t.species_temperature_k.size() != ns * nk || t.species_dust.size() != ns * nk ||
      t.species_presence.size() != ns * nk)
    throw std::invalid_argument("writeRadiationFieldNetcdf: bad size of the species arrays");
  const int ds = nc.defineDim("species", ns);
  const int v_a =
      defineDescribed(nc, "species_radius_um", {ds}, "grain radius of each species", "um");
  const int v_x = defineDescribed(nc, "species_tau_share", {ds},
                                  "species' share of the reference stellar-mean optical depth "
                                  "where fully present (P3 eq. 2)",
                                  "1");
  const int v_t = defineDescribed(
      nc, "species_temperature", {ds, dt, dr},
      "radiative-equilibrium temperature of each species in the band field", "K");
  const int v_d = defineDescribed(nc, "species_dust", {ds, dt, dr},
                                  "dust density of each species relative to D of P3 eq. 1 (its "
                                  "reservoir times its presence after sublimation)",
                                  "1");
  const int v_w = defineDescribed(
      nc, "species_presence", {ds, dt, dr},
      "fraction of each species' reservoir present after sublimation (W_s)", "1");
  for (int id : {v_t, v_d, v_w}) nc.defineDeflate(id, 4);
  std::string labels;
  for (const std::string& l : t.species_label) labels += (labels.empty() ? "" : " ") + l;
  nc.putTextAttribute(NC_GLOBAL, "species_labels", labels);
  return {v_a, v_x, v_t, v_d, v_w};
}

void putFieldSpecies(NetcdfFile& nc, const RadiationFieldTable& t, const std::array<int, 5>& ids) {
  nc.putVar(ids[0], t.species_radius_um);
  nc.putVar(ids[1], t.species_tau_share);
  putSlabs(nc, ids[2], t.species_temperature_k, t, "species field");
  putSlabs(nc, ids[3], t.species_dust, t, "species field");
  putSlabs(nc, ids[4], t.species_presence, t, "species field");
}

/// The import format's global attributes, then the table's own.
void putFieldGlobals(NetcdfFile& nc, const RadiationFieldTable& t) {
  nc.putTextAttribute(NC_GLOBAL, "Conventions", "CF-1.8");
  nc.putTextAttribute(NC_GLOBAL, "dustflow_format", kRadiationFieldFormat);
  nc.putTextAttribute(NC_GLOBAL, "length_unit", "R_in");
  nc.putDoubleAttribute(NC_GLOBAL, "r_in", 1.0);
  nc.putTextAttribute(NC_GLOBAL, "theta_convention", "colatitude");
  nc.putTextAttribute(NC_GLOBAL, "f_theta_sign",
                      "f_theta > 0 points along theta-hat, toward the midplane for z > 0");
  for (const auto& [k, v] : t.attributes) nc.putTextAttribute(NC_GLOBAL, k, v);
}

void putFieldBands(NetcdfFile& nc, const RadiationFieldTable& t, const std::array<int, 4>& ids) {
  nc.putVar(ids[0], t.band_edges_um);
  nc.putVar(ids[3], t.medium_q_ext_band);
  putSlabs(nc, ids[1], t.f_r_diff_band, t, "band field");
  putSlabs(nc, ids[2], t.f_theta_diff_band, t, "band field");
}

}  // namespace

void writeRadiationFieldNetcdf(const std::string& path, const RadiationFieldTable& t) {
  AtomicOutput out(path);
  {
    NetcdfFile nc = NetcdfFile::create(out.tempPath());
    const int dr = nc.defineDim("r", t.nR()), dt = nc.defineDim("theta", t.nTheta());
    const auto [vr, vt] = defineFieldAxes(nc, t, dr, dt);
    const FieldVars values = defineFieldValues(nc, t, dr, dt);
    const bool bands = t.nBands() > 0;
    const std::array<int, 4> band_ids =
        bands ? defineFieldBands(nc, t, dr, dt) : std::array<int, 4>{};
    const bool species = t.nSpecies() > 0;
    const std::array<int, 5> species_ids =
        species ? defineFieldSpecies(nc, t, dr, dt) : std::array<int, 5>{};
    putFieldGlobals(nc, t);
    nc.endDefine();
    nc.putVar(vr, t.r);
    nc.putVar(vt, t.theta);
    for (const auto& [id, data] : values)
      nc.putVar2D(id, t.nTheta(), t.nR(), thetaMajor(*data, t.nR(), t.nTheta()));
    if (bands) putFieldBands(nc, t, band_ids);
    if (species) putFieldSpecies(nc, t, species_ids);
    // Last: the digest of everything above (netCDF-4 takes an attribute in data mode).
    nc.putTextAttribute(NC_GLOBAL, kContentDigestAttribute, netcdfContentDigest(nc.id()));
    nc.close();
  }
  out.commit();
}

void writeRadiationFieldAscii(const std::string& path, const RadiationFieldTable& t) {
  if (t.nBands() > 0) {
    throw InputError(path +
                     ": the ASCII table format holds grey fields only; write a band field "
                     "(radfield.spectral = \"bands\") as netCDF (-o FIELD.nc)");
  }
  AtomicOutput out(path);
  {
    std::ofstream os(out.tempPath());
    if (!os) throw std::runtime_error("cannot write '" + out.tempPath() + "'");
    os << "# dustflow radiation field table (docs/radiation_field.md)\n";
    for (const auto& [k, v] : t.attributes) {
      std::string one = v;
      std::replace(one.begin(), one.end(), '\n', ' ');
      os << "# " << k << " = " << one << "\n";
    }
    os << "# length_unit = R_in\n# r_in = 1\n# theta_unit = degree\n# theta_convention = "
          "colatitude\n";
    os << "# f_theta > 0 points along theta-hat, toward the midplane for z > 0\n";
    os << "# columns = r theta f_r f_theta" << (t.tau.empty() ? "" : " tau")
       << (t.temperature_k.empty() ? "" : " temperature") << "\n";
    os << std::setprecision(12);
    for (std::size_t i = 0; i < t.nR(); ++i) {
      for (std::size_t j = 0; j < t.nTheta(); ++j) {
        os << t.r[i] << " " << t.theta[j] * 180.0 / kPi << " " << t.at(t.f_r, i, j) << " "
           << t.at(t.f_theta, i, j);
        if (!t.tau.empty()) os << " " << t.at(t.tau, i, j);
        if (!t.temperature_k.empty()) os << " " << t.at(t.temperature_k, i, j);
        os << "\n";
      }
    }
    if (!os) throw std::runtime_error("write failed for '" + out.tempPath() + "'");
  }
  out.commit();
}

}  // namespace dustflow

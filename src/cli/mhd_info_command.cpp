// dustflow mhd-info: summary of a PLUTO output folder or netCDF series, and the conversion of
// one to the other (--to-netcdf) (docs/ttau_wind.md "Reading MHD output", "netCDF series").
#include "dustflow/cli/mhd_info_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>

#include "dustflow/cli/output_policy.h"
#include "dustflow/core/input_error.h"

namespace dustflow {
namespace {

std::string formatG(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

int writeMhdInfo(const MhdSeries& s, std::ostream& out) {
  const PlutoGrid& g = s.grid();
  const bool nc = std::filesystem::is_regular_file(s.source());
  out << (nc ? "netCDF series " : "PLUTO series ") << s.source() << " ("
      << (nc ? (s.singlePrecision() ? "float32" : "float64")
             : (s.singlePrecision() ? "flt, float32" : "dbl, float64"))
      << ")\n";
  out << (nc ? "grid: " : "grid.out: ") << (g.version.empty() ? "unknown version" : g.version)
      << ", DIMENSIONS " << g.dimensions << ", GEOMETRY " << toString(g.geometry) << "\n";
  for (int a = 0; a < 3; ++a) {
    out << "  x" << a + 1 << ": " << g.x[a].size() << " cell(s) on ["
        << formatG("%.9g", g.x[a].lower()) << ", " << formatG("%.9g", g.x[a].upper()) << "]\n";
  }
  const std::vector<std::string> vars = s.variables(0);
  out << "variables:";
  for (const auto& v : vars) out << " " << v;
  out << "\ndumps: " << s.size() << ", t = " << formatG("%.9g", s.time(0)) << " ... "
      << formatG("%.9g", s.time(s.size() - 1)) << " (code units)\n";
  int bad = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::vector<std::string> names = s.variables(k);
    out << "  dump " << formatG("%4.0f", s.dumpIndex(k))
        << "  t = " << formatG("%-14.7g", s.time(k));
    try {
      const auto fields = s.read(k, names);
      for (std::size_t v = 0; v < fields.size(); ++v) {
        const auto [lo, hi] = std::minmax_element(fields[v].begin(), fields[v].end());
        out << "  " << names[v] << " [" << formatG("%.6g", *lo) << ", " << formatG("%.6g", *hi)
            << "]";
      }
      out << "\n";
    } catch (const InputError& err) {
      ++bad;
      out << "  UNREADABLE: " << err.what() << "\n";
    }
  }
  return bad;
}

int mhdInfoCommand(const CommandOptions& opt) {
  if (!opt.mhd_to_netcdf.empty()) {
    std::vector<std::string> inputs = {opt.mhd_directory};
    std::error_code ec;
    if (std::filesystem::is_directory(opt.mhd_directory, ec))
      for (const auto& e : std::filesystem::directory_iterator(opt.mhd_directory, ec)) inputs.push_back(e.path().string());
    checkOutputPath(opt.mhd_to_netcdf, opt.force, inputs);
  }
  const std::unique_ptr<MhdSeries> s = openMhdSeries(opt.mhd_directory, opt.mhd_format);
  const int bad = writeMhdInfo(*s, std::cout);
  if (bad > 0) {
    std::cerr << "dustflow: error: " << bad << " of " << s->size()
              << " listed dumps cannot be read (see the UNREADABLE lines)\n";
    return 2;
  }
  if (!opt.mhd_to_netcdf.empty()) {  // the netCDF alternative (docs/ttau_wind.md)
    const std::size_t n =
        writeMhdNetcdf(opt.mhd_to_netcdf, *s, opt.mhd_density_unit_kg_m3, opt.command_line);
    std::cout << "wrote " << n << " snapshots -> " << opt.mhd_to_netcdf << "\n";
  }
  return 0;
}

}  // namespace dustflow

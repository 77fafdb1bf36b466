#include "dustflow/io/grid_writer.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "dustflow/io/cf_attributes.h"
#include "dustflow/io/netcdf_file.h"

namespace dustflow {
namespace {

constexpr int kDeflateLevel = 1;

void validateGrid(const std::vector<double>& rho_rstar, const std::vector<double>& z_rstar,
                  const std::vector<GridVariable>& vars) {
  if (rho_rstar.empty() || z_rstar.empty()) {
    throw std::invalid_argument("writeGridFile: the rho and z axes must not be empty");
  }
  const std::size_t n = rho_rstar.size() * z_rstar.size();
  for (const GridVariable& v : vars) {
    if (v.name.empty()) throw std::invalid_argument("writeGridFile: variable without a name");
    if (v.data.size() != n) {
      throw std::invalid_argument("writeGridFile: variable '" + v.name + "' has " +
                                  std::to_string(v.data.size()) +
                                  " values, expected n_z * n_rho = " + std::to_string(n));
    }
  }
}

struct Axis {
  int dim_id;
  int var_id;
};

// A coordinate variable in R* [scaled] over its own dimension, with its CF axis (X or Z).
Axis defineAxis(NetcdfFile& file, const std::string& name, const std::string& long_name,
                const char* cf_axis, std::size_t length, const UnitSystem& units) {
  Axis axis{file.defineDim(name, length), -1};
  axis.var_id = file.defineVar(name, NC_DOUBLE, {axis.dim_id});
  file.putTextAttribute(axis.var_id, "long_name", long_name);
  file.putTextAttribute(axis.var_id, "axis", cf_axis);
  putStellarRadiusUnits(file, axis.var_id, units);
  return axis;
}

int defineField(NetcdfFile& file, const GridVariable& v, int z_dim, int rho_dim) {
  const int var_id = file.defineVar(v.name, NC_DOUBLE, {z_dim, rho_dim});
  file.defineDeflate(var_id, kDeflateLevel);
  file.putTextAttribute(var_id, "long_name", v.long_name.empty() ? v.name : v.long_name);
  file.putTextAttribute(var_id, "units", v.units.empty() ? "1" : v.units);
  return var_id;
}

void writeContents(NetcdfFile& file, const std::vector<double>& rho_rstar,
                   const std::vector<double>& z_rstar, const std::vector<GridVariable>& vars,
                   const UnitSystem& units, const TrajectoryFileInfo& info) {
  putCommonGlobalAttributes(file, units, info);
  const Axis z = defineAxis(file, "z", "height above the disc midplane", "Z", z_rstar.size(), units);
  const Axis rho =
      defineAxis(file, "rho", "cylindrical radius (distance from the stellar rotation axis)", "X",
                 rho_rstar.size(), units);
  std::vector<int> field_vars;
  for (const GridVariable& v : vars)
    field_vars.push_back(defineField(file, v, z.dim_id, rho.dim_id));
  file.endDefine();
  file.putVar(z.var_id, z_rstar);      // [R*]
  file.putVar(rho.var_id, rho_rstar);  // [R*]
  for (std::size_t i = 0; i < vars.size(); ++i) {
    file.putVar2D(field_vars[i], z_rstar.size(), rho_rstar.size(), vars[i].data);
  }
}

}  // namespace

void writeGridFile(const std::string& path, const std::vector<double>& rho_rstar,
                   const std::vector<double>& z_rstar, const std::vector<GridVariable>& vars,
                   const UnitSystem& units, const TrajectoryFileInfo& info) {
  validateGrid(rho_rstar, z_rstar, vars);
  AtomicOutput output(path);
  NetcdfFile file = NetcdfFile::create(output.tempPath());
  writeContents(file, rho_rstar, z_rstar, vars, units, info);
  file.close();
  output.commit();
}

}  // namespace dustflow

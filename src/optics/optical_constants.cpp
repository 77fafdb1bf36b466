#include "dustflow/optics/optical_constants.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "dustflow/core/input_error.h"
#include "dustflow/core/input_file.h"

namespace dustflow {
namespace {

constexpr double kGramPerCm3ToKgPerM3 = 1000.0;
// Largest n or k accepted. Solids stay below about 2e3 up to millimetre wavelengths (a Drude
// metal at 1 mm); larger values are a broken table, and would make the Mie series unbounded.
constexpr double kMaxIndex = 1e4;
// Largest .lnk table read (the largest shipped, Draine 2003, is 37 kB).
constexpr std::size_t kMaxLnkBytes = 16u << 20;  // 16 MiB

[[noreturn]] void failAt(const std::string& path, int line, const std::string& message) {
  throw InputError(path + ":" + std::to_string(line) + ": " + message);
}

bool isIgnorable(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return true;
  const char c = text[first];
  return c == '#' || c == '!' || c == '*';
}

std::vector<std::string> splitFields(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> fields;
  for (std::string field; stream >> field;) fields.push_back(field);
  return fields;
}

/// Parses one whole field as a finite double, or fails naming the column.
double parseNumber(const std::string& field, const std::string& what, const std::string& path,
                   int line) {
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0' || !std::isfinite(value)) {
    failAt(path, line, "cannot read '" + field + "' as a number; expected a finite " + what);
  }
  return value;
}

struct LnkHeader {
  int line = 0;
  long count = 0;
};

LnkHeader parseHeader(const std::vector<std::string>& fields, const std::string& path, int line,
                      OpticalConstants& out) {
  const double count = parseNumber(fields[0], "wavelength count N_lambda", path, line);
  const double density = parseNumber(fields[1], "bulk density [g cm^-3]", path, line);
  if (count < 1.0 || count != std::floor(count) || count > 1e8) {  // (long) of 1e49 is UB
    failAt(path, line, "header N_lambda = " + fields[0] + "; expected a positive integer <= 1e8");
  }
  if (!(density > 0.0)) {
    failAt(path, line, "header density = " + fields[1] + "; expected a positive value [g cm^-3]");
  }
  out.bulk_density_kg_m3 = density * kGramPerCm3ToKgPerM3;
  return LnkHeader{line, static_cast<long>(count)};
}

void appendRow(const std::vector<std::string>& fields, const std::string& path, int line,
               OpticalConstants& out) {
  const double lambda = parseNumber(fields[0], "wavelength [um]", path, line);
  const double n = parseNumber(fields[1], "refractive index n", path, line);
  const double k = parseNumber(fields[2], "absorption index k", path, line);
  if (!(lambda > 0.0)) failAt(path, line, "wavelength " + fields[0] + "; expected > 0 um");
  if (!out.wavelength_um.empty() && !(lambda > out.wavelength_um.back())) {
    std::ostringstream previous;
    previous << out.wavelength_um.back();
    failAt(path, line,
           "wavelength " + fields[0] + " um is not increasing; expected > " + previous.str());
  }
  if (!(n > 0.0) || n > kMaxIndex) failAt(path, line, "n = " + fields[1] + "; expected 0 < n <= 1e4");
  if (k < 0.0 || k > kMaxIndex) failAt(path, line, "k = " + fields[2] + "; expected 0 <= k <= 1e4");
  out.wavelength_um.push_back(lambda);
  out.n.push_back(n);
  out.k.push_back(k);
}

void checkComplete(const OpticalConstants& out, const LnkHeader& header, int last_line) {
  if (out.wavelength_um.empty()) {
    failAt(out.source, last_line, "end of file; expected rows 'lambda[um] n k'");
  }
  const auto rows = static_cast<long>(out.wavelength_um.size());
  if (header.line > 0 && rows != header.count) {
    failAt(out.source, header.line,
           "header declares " + std::to_string(header.count) + " wavelengths but the file has " +
               std::to_string(rows) + " data rows; expected the counts to match");
  }
}

}  // namespace

OpticalConstants readLnk(const std::string& path) {
  std::istringstream file(readInputFile(path, "an optical-constants (.lnk) table", kMaxLnkBytes));
  OpticalConstants out;
  out.source = path;
  LnkHeader header;
  int line = 0;
  for (std::string text; std::getline(file, text);) {
    ++line;
    if (isIgnorable(text)) continue;
    const auto fields = splitFields(text);
    const bool first_data_line = out.wavelength_um.empty() && header.line == 0;
    if (first_data_line && fields.size() == 2) {
      header = parseHeader(fields, path, line, out);
    } else if (fields.size() == 3) {
      appendRow(fields, path, line, out);
    } else {
      failAt(path, line,
             "found " + std::to_string(fields.size()) + " columns; expected 3 (lambda[um] n k)" +
                 (first_data_line ? " or a 2-column header (N_lambda rho[g cm^-3])" : ""));
    }
  }
  checkComplete(out, header, line);
  return out;
}

std::complex<double> refractiveIndexAt(const OpticalConstants& constants, double wavelength_um) {
  const auto& lambda = constants.wavelength_um;
  if (lambda.empty()) throw std::invalid_argument("refractiveIndexAt: empty optical constants");
  if (wavelength_um <= lambda.front()) return {constants.n.front(), constants.k.front()};
  if (wavelength_um >= lambda.back()) return {constants.n.back(), constants.k.back()};
  const auto upper = std::upper_bound(lambda.begin(), lambda.end(), wavelength_um);
  const auto i = static_cast<std::size_t>(upper - lambda.begin());
  // Linear in ln λ between rows i-1 and i.
  const double t = std::log(wavelength_um / lambda[i - 1]) / std::log(lambda[i] / lambda[i - 1]);
  const double n = constants.n[i - 1] + t * (constants.n[i] - constants.n[i - 1]);
  const double k = constants.k[i - 1] + t * (constants.k[i] - constants.k[i - 1]);
  return {n, k};
}

}  // namespace dustflow

// dbl.out / flt.out parser: one line per dump, "index time dt step mode endianness vars..."
// (docs/ttau_wind.md "Reading MHD output").
#include <cmath>
#include <fstream>
#include <sstream>

#include "dustflow/core/input_error.h"
#include "dustflow/core/input_file.h"
#include "dustflow/io/pluto_reader.h"

namespace dustflow {
namespace {

[[noreturn]] void listError(const std::string& origin, int line, const std::string& what) {
  throw InputError(origin + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

PlutoDumpEntry parseEntry(const std::string& text, const std::string& origin, int line) {
  std::istringstream is(text);
  std::vector<std::string> cols;
  for (std::string c; is >> c;) cols.push_back(c);
  if (cols.size() < 7)
    listError(origin, line,
              "expected 'index time dt step single_file|multiple_files little|big var...', got " +
                  std::to_string(cols.size()) + " columns");
  PlutoDumpEntry e;
  e.line = line;
  try {
    std::size_t used = 0;
    e.index = std::stoi(cols[0], &used);
    if (used != cols[0].size()) throw std::invalid_argument("index");
    e.time = std::stod(cols[1]);
    e.dt = std::stod(cols[2]);
    e.step = std::stol(cols[3]);
  } catch (const std::exception&) {
    listError(origin, line, "expected numbers in the first four columns, got '" + text + "'");
  }
  if (!std::isfinite(e.time) || !std::isfinite(e.dt))
    listError(origin, line, "non-finite time or dt in '" + text + "'; expected finite numbers");
  if (cols[4] == "single_file") {
    e.multiple_files = false;
  } else if (cols[4] == "multiple_files") {
    e.multiple_files = true;
  } else {
    listError(origin, line, "expected single_file or multiple_files, got '" + cols[4] + "'");
  }
  if (cols[5] == "little") {
    e.big_endian = false;
  } else if (cols[5] == "big") {
    e.big_endian = true;
  } else {
    listError(origin, line, "expected endianness little or big, got '" + cols[5] + "'");
  }
  e.variables.assign(cols.begin() + 6, cols.end());
  return e;
}

}  // namespace

PlutoOutputList parsePlutoOutputList(std::istream& in, const std::string& origin,
                                     PlutoPrecision precision) {
  PlutoOutputList list;
  list.precision = precision;
  list.path = origin;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    PlutoDumpEntry e = parseEntry(text, origin, line);
    if (!list.dumps.empty()) {
      const PlutoDumpEntry& prev = list.dumps.back();
      if (!(e.time > prev.time))
        listError(origin, line,
                  "dump times must increase: dump " + std::to_string(e.index) +
                      " at t = " + std::to_string(e.time) + " follows dump " +
                      std::to_string(prev.index) + " at t = " + std::to_string(prev.time));
      if (e.index <= prev.index)
        listError(origin, line,
                  "dump indices must increase: " + std::to_string(e.index) + " follows " +
                      std::to_string(prev.index));
    }
    list.dumps.push_back(std::move(e));
  }
  if (list.dumps.empty()) listError(origin, 0, "lists no dumps");
  return list;
}

PlutoOutputList readPlutoOutputList(const std::string& path, PlutoPrecision precision) {
  std::istringstream in(readInputFile(path, "a PLUTO dump list", kMaxTextInputBytes));
  return parsePlutoOutputList(in, path, precision);
}

}  // namespace dustflow

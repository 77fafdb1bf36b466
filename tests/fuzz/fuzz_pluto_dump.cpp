// libFuzzer harness: a whole PLUTO output folder through PlutoSeries (grid.out, dbl.out/flt.out
// and the binary dump reader, single_file / multiple_files, both endiannesses).
// Input layout: one byte ('f': flt.out, float32; otherwise dbl.out, float64), the grid.out
// text, a line "%%", the dump list text, a line "%%", then the raw dump bytes (written as every
// file of the first listed dump).
// Properties: only InputError for bad input; an accepted read returns grid().cells() finite
// values per requested variable.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "dustflow/config/config.h"
#include "dustflow/io/pluto_reader.h"
#include "fuzz_util.h"

namespace fs = std::filesystem;

namespace dustflow::fuzz {

int plutoDump(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  const bool flt = data[0] == 'f';
  ++data;
  --size;
  const std::string all(reinterpret_cast<const char*>(data), size);
  const auto a = all.find("\n%%\n");
  if (a == std::string::npos) return 0;
  const auto b = all.find("\n%%\n", a + 4);
  if (b == std::string::npos) return 0;
  const std::string grid = all.substr(0, a + 1), list = all.substr(a + 4, b + 1 - (a + 4));
  const std::size_t dump_at = b + 4;
  const std::string dir = scratchDir() + "/series";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  writeBytes(dir + "/grid.out", reinterpret_cast<const std::uint8_t*>(grid.data()), grid.size());
  writeBytes(dir + (flt ? "/flt.out" : "/dbl.out"),
                   reinterpret_cast<const std::uint8_t*>(list.data()), list.size());
  try {
    const PlutoSeries s = PlutoSeries::open(dir, "auto");
    const PlutoDumpEntry& e = s.list().dumps.front();
    for (const std::string& v : e.variables) {  // never let a listed name escape the folder,
      // nor exceed what a file name can hold (the reader then reports a missing dump)
      if (v.find('/') != std::string::npos || v == "." || v == ".." || v.size() > 200) return 0;
    }
    for (const std::string& v : e.multiple_files ? e.variables : std::vector<std::string>{""})
      writeBytes(s.dumpPath(0, v), data + dump_at, size - dump_at);
    (void)s.dumpExists(0);
    const auto fields = s.read(0, e.variables);
    if (fields.size() != e.variables.size()) propertyFailed("wrong number of fields");
    for (const auto& f : fields) {
      if (f.size() != s.grid().cells()) propertyFailed("field size is not the cell count");
      for (double x : f)
        if (!std::isfinite(x)) propertyFailed("non-finite value accepted");
    }
    if (s.size() > 1) (void)s.read(1, {e.variables.front()});  // missing dump: InputError
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace dustflow::fuzz

#ifndef DUSTFLOW_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dustflow::fuzz::plutoDump(data, size);
}
#endif

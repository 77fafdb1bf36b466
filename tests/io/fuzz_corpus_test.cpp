// Replays the libFuzzer seed corpora (tests/fuzz/corpus/<target>/) and every crash found by
// fuzzing (tests/fuzz/regressions/<target>/) through the same harness code in the unit suite
// (and so under ASan/UBSan in the sanitized build): each input must be accepted or rejected with
// InputError, and the harness's properties must hold (docs/reliability.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../support/test_paths.h"
#include "dustflow/config/config.h"

#define DUSTFLOW_FUZZ_NO_ENTRY
#include "../fuzz/fuzz_config.cpp"
#include "../fuzz/fuzz_field_ascii.cpp"
#include "../fuzz/fuzz_field_netcdf.cpp"
#include "../fuzz/fuzz_lnk.cpp"
#include "../fuzz/fuzz_pluto_dump.cpp"
#include "../fuzz/fuzz_pluto_grid.cpp"
#include "../fuzz/fuzz_pluto_list.cpp"
#include "../fuzz/fuzz_toml_structure.cpp"

namespace dustflow {
namespace {

using Harness = int (*)(const std::uint8_t*, std::size_t);

// Under AddressSanitizer, whose fill of new memory turns libhdf5's read of an uninitialised
// pointer into a crash inside the library (tests/fuzz/run.sh), the inputs named hdf5_* are not
// replayed: they reproduce a fault of the system's libhdf5, not of dustflow.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

bool libraryFault(const std::filesystem::path& p) {
  return p.filename().string().rfind("hdf5_", 0) == 0;
}

/// Runs every file of corpus/<target> and regressions/<target>; returns how many ran.
int replay(const std::string& target, Harness harness) {
  int n = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const std::filesystem::path dir =
        std::filesystem::path(test::sourceDir()) / "tests/fuzz" / kind / target;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (kAddressSanitizer && libraryFault(e.path())) continue;
      std::ifstream in(e.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
      EXPECT_NO_THROW(harness(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()))
          << e.path();
      ++n;
    }
  }
  return n;
}

TEST(FuzzCorpus, ConfigLoader) { EXPECT_GE(replay("config", fuzz::config), 5); }
TEST(FuzzCorpus, PlutoGrid) { EXPECT_GE(replay("pluto_grid", fuzz::plutoGrid), 4); }
TEST(FuzzCorpus, PlutoDumpList) { EXPECT_GE(replay("pluto_list", fuzz::plutoList), 3); }
TEST(FuzzCorpus, PlutoDumpReader) { EXPECT_GE(replay("pluto_dump", fuzz::plutoDump), 5); }
TEST(FuzzCorpus, LnkParser) { EXPECT_GE(replay("lnk", fuzz::lnk), 4); }
TEST(FuzzCorpus, TomlStructure) { EXPECT_GE(replay("toml_structure", fuzz::tomlStructure), 8); }
TEST(FuzzCorpus, AsciiFieldReader) { EXPECT_GE(replay("field_ascii", fuzz::fieldAscii), 3); }
TEST(FuzzCorpus, NetcdfFieldReader) { EXPECT_GE(replay("field_netcdf", fuzz::fieldNetcdf), 2); }

// The seeds themselves exercise both outcomes: the valid ones are accepted by the readers.
TEST(FuzzCorpus, ValidSeedsAreAccepted) {
  const std::string c = test::sourceDir() + "/tests/fuzz/corpus/";
  EXPECT_NO_THROW(readLnk(c + "lnk/with_header.lnk"));
  EXPECT_NO_THROW(readLnk(c + "lnk/no_header.lnk"));
  EXPECT_NO_THROW(readRadiationFieldTable(c + "field_ascii/colatitude_rmajor.txt"));
  EXPECT_NO_THROW(readRadiationFieldTable(c + "field_ascii/elevation_au_thetamajor.txt"));
  EXPECT_NO_THROW(readPlutoGrid(c + "pluto_grid/spherical_43.out"));
  EXPECT_NO_THROW(readPlutoGrid(c + "pluto_grid/polar_44.out"));
  EXPECT_THROW(readPlutoGrid(c + "pluto_grid/truncated.out"), InputError);
  EXPECT_THROW(readLnk(c + "lnk/nan.lnk"), InputError);
  EXPECT_THROW(readRadiationFieldTable(c + "field_ascii/nan.txt"), InputError);
  // The netCDF seeds record their digest, and the netCDF-3 copy reads to the same numbers.
  const RadiationFieldTable four = readRadiationFieldTable(c + "field_netcdf/two_species_bands.nc");
  const RadiationFieldTable three =
      readRadiationFieldTable(c + "field_netcdf/two_species_bands_classic.nc");
  EXPECT_EQ(four.nSpecies(), 2u);
  EXPECT_EQ(four.nBands(), 2u);
  EXPECT_TRUE(fuzz::sameAsSeed(three, four));
}

// Found by fuzz_lnk: a header count of 4.4e49 wavelengths was cast to long (undefined
// behaviour, UBSan float-cast-overflow) before the count check.
TEST(FuzzRegression, HugeLnkHeaderCountIsAnInputError) {
  const std::string path = test::sourceDir() + "/tests/fuzz/regressions/lnk/huge_header_count.lnk";
  try {
    readLnk(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huge_header_count.lnk:1: header N_lambda"),
              std::string::npos)
        << e.what();
  }
}

// Found by fuzz_config: a control character (here U+0008 from the escape \b) in a [[variants]]
// set string was dumped into the effective TOML unescaped, which TOML forbids, so the dump of an
// accepted configuration did not read back.
TEST(FuzzRegression, ControlCharactersInStringsAreEscapedInTheEffectiveToml) {
  const std::string path =
      test::sourceDir() +
      "/tests/fuzz/regressions/config/control_character_in_a_variant_override.toml";
  const Config c = loadConfig(path);
  const std::string dump = effectiveToml(c);
  EXPECT_NE(dump.find("\\u0008"), std::string::npos);
  const Config back = parseConfig(dump, "effective.toml");
  ASSERT_EQ(back.variants.size(), c.variants.size());
  EXPECT_EQ(back.variants[1].overrides, c.variants[1].overrides);
}

// Found by fuzz_field_ascii: a second '# columns' line after data rows left rows of different
// widths, read past their end (ASan heap-buffer-overflow).
TEST(FuzzRegression, AColumnsLineAfterTheDataIsAnInputError) {
  const std::string path =
      test::sourceDir() + "/tests/fuzz/regressions/field_ascii/columns_redefined_after_data.txt";
  try {
    readRadiationFieldTable(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a '# columns = ...' line after data rows"),
              std::string::npos)
        << e.what();
  }
}

// Found by fuzz_field_netcdf: a damaged dense link table of the HDF5 root group, on which
// libhdf5 1.10 (H5G__dense_iterate, H5G__link_release_table) frees a pointer it never set while
// nc_open reads the file. Not a fault of dustflow: the plain build refuses the file through
// the library's error ("cannot open as netCDF"; valgrind still sees the uninitialised read);
// under AddressSanitizer the library crashes.
TEST(FuzzRegression, AFieldFileWithADamagedHdf5LinkTableIsAnInputError) {
  if (kAddressSanitizer) GTEST_SKIP() << "libhdf5 reads uninitialised memory on this file";
  const std::string path =
      test::sourceDir() + "/tests/fuzz/regressions/field_netcdf/hdf5_uninitialised_link_table.nc";
  try {
    readRadiationFieldTable(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hdf5_uninitialised_link_table.nc"), std::string::npos)
        << e.what();
  }
}

// Found by fuzz_field_netcdf: a netCDF-3 header whose variable claims 320 million dimensions
// made libnetcdf's nc_open allocate 6.4 GB for their ids. The header check before nc_open now
// refuses a count that the bytes left in the file cannot hold.
TEST(FuzzRegression, ANetcdf3HeaderCountBeyondTheFileIsRefusedBeforeTheLibraryAllocates) {
  const std::string path =
      test::sourceDir() + "/tests/fuzz/regressions/field_netcdf/dimension_count_beyond_the_file.nc";
  try {
    readRadiationFieldTable(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated: the header is cut short"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dustflow

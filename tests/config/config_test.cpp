#include "dustflow/config/config.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_paths.h"
#include "dustflow/core/units.h"

namespace dustflow {
namespace {

const char* kMinimal = R"(
[[grains]]
rho_rstar = 46.0
z_rstar = 1.0
)";

std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parseConfig(text, "test.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreThePaperHerbigAeModel) {
  const Config c = parseConfig(kMinimal, "test.toml");
  EXPECT_DOUBLE_EQ(c.star.luminosity_lsun, 35.0);  // P3 §2.1
  EXPECT_DOUBLE_EQ(c.star.temperature_k, 10000.0);
  EXPECT_DOUBLE_EQ(c.disc.r_in_rstar, 44.28);
  EXPECT_DOUBLE_EQ(c.disc.h0, 1800.0);
  EXPECT_DOUBLE_EQ(c.disc.p, 2.0);
  EXPECT_DOUBLE_EQ(c.disc.m, 1.25);
  EXPECT_DOUBLE_EQ(c.disc.psi_thin, 1.0);
  EXPECT_DOUBLE_EQ(c.disc.psi_thick, 4.0);
  ASSERT_EQ(c.grains.size(), 1u);
  EXPECT_DOUBLE_EQ(c.grains[0].rho_rstar, 46.0);
  EXPECT_EQ(c.grains[0].velocity, InitialVelocity::Gas);
  EXPECT_EQ(c.events.tau_levels, (std::vector<double>{0.1, 1.0}));
}

TEST(Config, AuLengthsAreConvertedOnceToStellarRadii) {
  const Config c = parseConfig(R"(
[disc]
r_in_au = 0.412
[[grains]]
rho_au = 0.42
z_au = 0.01
)", "t.toml");
  const UnitSystem u(2.0, 2.0);
  EXPECT_NEAR(c.disc.r_in_rstar, 0.412 * constants::kAu_m / u.length_m(), 1e-9);
  EXPECT_NEAR(c.disc.r_in_rstar, 44.28, 0.05);  // R_in = 44.28 R* = 0.412 au
  EXPECT_NEAR(*c.grains[0].z_rstar, u.auToScaled(0.01), 1e-12);
}

TEST(Config, UnknownKeyIsRejectedWithSectionAndLine) {
  const std::string e = errorOf("[disc]\nh0 = 1800\nflaring = 3\n[[grains]]\nrho_rstar = 46\nz_rstar = 1\n");
  EXPECT_NE(e.find("test.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("disc.flaring"), std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
}

TEST(Config, UnknownSectionIsRejected) {
  const std::string e = errorOf(std::string(kMinimal) + "[solver]\nx = 1\n");
  EXPECT_NE(e.find("solver"), std::string::npos) << e;
}

TEST(Config, WrongTypeNamesKeyAndExpectation) {
  const std::string e = errorOf("[star]\nmass_msun = \"two\"\n" + std::string(kMinimal));
  EXPECT_NE(e.find("star.mass_msun"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(Config, SyntaxErrorReportsLine) {
  const std::string e = errorOf("[star]\nmass_msun = 2\nradius_rsun = = 2\n");
  EXPECT_NE(e.find("syntax error at line 3"), std::string::npos) << e;
}

TEST(Config, UnphysicalValuesAreRejected) {
  EXPECT_NE(errorOf("[grain]\nradius_um = -2\n" + std::string(kMinimal)).find("grain.radius_um"),
            std::string::npos);
  EXPECT_NE(errorOf("[integrator]\nrtol = 0.5\n" + std::string(kMinimal)).find("integrator.rtol"),
            std::string::npos);
  EXPECT_NE(errorOf("[events]\nr_min_rstar = 50\nr_max_rstar = 40\n" + std::string(kMinimal))
                .find("r_max_rstar"),
            std::string::npos);
  EXPECT_NE(errorOf("[[grains]]\nrho_rstar = -4\nz_rstar = 0\n").find("grains[0].rho_rstar"),
            std::string::npos);
}

TEST(Config, IntegratorMethodsAndTheirOptions) {
  const Config d = parseConfig(kMinimal, "test.toml");
  EXPECT_EQ(d.integrator.method, MethodChoice::Auto);
  EXPECT_FALSE(d.integrator.stability_limit_detection);
  EXPECT_EQ(d.integrator.ark_order, 0);
  const Config a = parseConfig(kMinimal, "t.toml", {"integrator.method=\"ark-imex\"",
                                                    "integrator.ark_order=5"});
  EXPECT_EQ(a.integrator.method, MethodChoice::ArkImex);
  EXPECT_EQ(a.integrator.ark_order, 5);
  EXPECT_EQ(parseConfig(kMinimal, "t.toml", {"integrator.method=\"dirk\""}).integrator.method,
            MethodChoice::Dirk);
  EXPECT_TRUE(parseConfig(kMinimal, "t.toml", {"integrator.stability_limit_detection=true"})
                  .integrator.stability_limit_detection);
  // Each rule names its key.
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"integrator.method=\"ark\""}, "integrator.method"},
      {{"integrator.ark_order=2"}, "integrator.ark_order"},
      {{"integrator.ark_order=6"}, "integrator.ark_order"},
      {{"integrator.stability_limit_detection=1"}, "integrator.stability_limit_detection"},
      {{"integrator.stability_limit_detection=true", "integrator.method=\"adams\""},
       "integrator.stability_limit_detection"},
      {{"integrator.stability_limit_detection=true", "integrator.method=\"dirk\""},
       "integrator.stability_limit_detection"},
      {{"integrator.stability_limit_detection=true", "integrator.linear_solver=\"klu-batch\""},
       "integrator.stability_limit_detection"},
      {{"integrator.method=\"ark-imex\"", "integrator.linear_solver=\"klu-batch\""},
       "integrator.linear_solver"},
  };
  for (const auto& [sets, key] : bad) {
    const std::string e = errorOf(kMinimal, sets);
    EXPECT_NE(e.find(key), std::string::npos) << sets.front() << ": " << e;
  }
}

TEST(Config, StartInsideTheStarOrOutsideTheDomainIsRejected) {
  const std::string star = errorOf("[events]\nr_min_rstar = 1\n[[grains]]\nrho_rstar = 0.5\nz_rstar = 0.1\n");
  EXPECT_NE(star.find("inside the star"), std::string::npos) << star;
  const std::string out = errorOf("[[grains]]\nrho_rstar = 500\nz_rstar = 0\n");
  EXPECT_NE(out.find("outside the domain"), std::string::npos) << out;
  EXPECT_NE(out.find("line 2"), std::string::npos) << out;
}

TEST(Config, StartNeedsHeightOrTauButNotBoth) {
  EXPECT_NE(errorOf("[[grains]]\nrho_rstar = 46\n").find("start height"), std::string::npos);
  EXPECT_NE(errorOf("[[grains]]\nrho_rstar = 46\nz_rstar = 1\ntau = 0.1\n").find("not both"),
            std::string::npos);
  EXPECT_NE(errorOf("").find("no [[grains]]"), std::string::npos);
}

TEST(Config, SetOverridesApplyWithTomlValueSyntax) {
  const Config c = parseConfig(kMinimal, "t.toml",
                               {"integrator.rtol=1e-6", "radiation.mode=off", "events.tau_levels=[0.5]",
                                "output.path=\"x.nc\""});
  EXPECT_DOUBLE_EQ(c.integrator.rtol, 1e-6);
  EXPECT_EQ(c.radiation.mode, RadiationMode::Off);
  EXPECT_EQ(c.events.tau_levels, std::vector<double>{0.5});
  EXPECT_EQ(c.output.path, "x.nc");
  EXPECT_NE(errorOf(kMinimal, {"integrator.bogus=1"}).find("integrator.bogus"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal, {"novalue"}).find("section.key=value"), std::string::npos);
}

TEST(Config, EffectiveTomlRoundTripsAndIncludesDefaults) {
  const Config a = parseConfig(std::string("[grain]\nradius_um = 0.5\n") + kMinimal +
                                   "label = \"g\"\nvelocity = \"steady\"\n",
                               "t.toml", {"integrator.t_end_days=12.5"});
  const std::string text = effectiveToml(a);
  EXPECT_NE(text.find("stiffness_threshold"), std::string::npos);  // a default, dumped
  const Config b = parseConfig(text, "dump.toml");
  EXPECT_DOUBLE_EQ(b.integrator.t_end_days, 12.5);
  EXPECT_DOUBLE_EQ(b.grains[0].grain.radius_um, 0.5);
  EXPECT_EQ(b.grains[0].velocity, InitialVelocity::Steady);
  EXPECT_EQ(b.grains[0].label, "g");
  EXPECT_EQ(effectiveToml(b).substr(effectiveToml(b).find('\n')),
            text.substr(text.find('\n')));  // identical apart from the origin comment
}

TEST(Config, MissingFileIsAnInputError) {
  EXPECT_THROW(loadConfig("/nonexistent/dir/none.toml"), InputError);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

TEST(ConfigOptics, MieNeedsOpticalConstants) {
  const std::string e = errorOf("[grain]\nq_star = \"mie\"\n" + std::string(kMinimal));
  EXPECT_NE(e.find("grain.q_star"), std::string::npos) << e;
  EXPECT_NE(e.find("optical_constants"), std::string::npos) << e;
  EXPECT_NE(errorOf("[grain]\nq_star = \"big\"\n" + std::string(kMinimal)).find("\"mie\""),
            std::string::npos);
}

TEST(ConfigOptics, RelativeTablePathIsResolvedAgainstTheConfigFolder) {
  const Config c = parseConfig(std::string("[grain]\nq_star = \"mie\"\noptical_constants = \"x/ol.lnk\"\n"
                                           "density_kg_m3 = \"lnk\"\nq_choice = \"radiation_pressure\"\n") +
                                   kMinimal,
                               "/some/dir/run.toml");
  EXPECT_TRUE(c.grain.q_star_mie);
  EXPECT_TRUE(c.grain.density_from_file);
  EXPECT_EQ(c.grain.optical_constants, "/some/dir/x/ol.lnk");
  EXPECT_EQ(c.grain.q_choice, QStarChoice::RadiationPressure);
  EXPECT_TRUE(c.grains[0].grain.q_star_mie);  // [[grains]] inherit [grain]
  const Config d = parseConfig(effectiveToml(c), "/other/dump.toml");
  EXPECT_EQ(d.grain.optical_constants, "/some/dir/x/ol.lnk");
}

TEST(ConfigRadiation, RelativeFieldFileIsResolvedAgainstTheConfigFolder) {
  const Config c = parseConfig(std::string("[radiation]\nmode = \"field\"\nfield_file = \"../f/field.nc\"\n") +
                                   kMinimal,
                               "/some/dir/run.toml");
  EXPECT_EQ(c.radiation.field_file, "/some/f/field.nc");
  // The dump holds the absolute path, so re-reading it elsewhere finds the same file.
  const Config d = parseConfig(effectiveToml(c), "/other/dump.toml");
  EXPECT_EQ(d.radiation.field_file, "/some/f/field.nc");
  const Config a = parseConfig(std::string("[radiation]\nmode = \"field\"\nfield_file = \"/abs/f.nc\"\n") +
                                   kMinimal, "/some/dir/run.toml");
  EXPECT_EQ(a.radiation.field_file, "/abs/f.nc");
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

const char* kSeeds = R"(
[[seeds]]
kind = "grid"
label = "layer"
rho_rstar = [45.0, 50.0]
tau = [0.1, 1.0]
n_rho = 3
n_tau = 4
cells = true
radius_um = [1.0, 2.0]
[[seeds]]
kind = "random"
rho_rstar = [45.0, 55.0]
z_rstar = [0.5, 2.0]
n = 10
seed = 42
radius_um_log = [0.1, 10.0, 3]
)";

TEST(ConfigSeeds, GridAndRandomExpandIntoGrainsAndCells) {
  const Config c = parseConfig(kSeeds, "s.toml");
  ASSERT_EQ(c.grains.size(), 2u * 12 + 3u * 10);
  // Grid: ϱ linear, τ log-spaced; cells in fours per radius.
  EXPECT_DOUBLE_EQ(c.grains[0].rho_rstar, 45.0);
  EXPECT_DOUBLE_EQ(*c.grains[0].tau, 0.1);
  EXPECT_NEAR(*c.grains[1].tau, std::pow(10.0, -2.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(*c.grains[3].tau, 1.0);
  EXPECT_DOUBLE_EQ(c.grains[4].rho_rstar, 47.5);
  EXPECT_DOUBLE_EQ(c.grains[12].grain.radius_um, 2.0);
  ASSERT_EQ(c.cells.size(), 2u * 2 * 3);
  EXPECT_EQ(c.cells[0], (std::array<int, 4>{0, 4, 5, 1}));
  EXPECT_EQ(c.cells[6][0], 12);  // second radius' grid
  // Random: inside the box, log radii, reproducible from the seed.
  for (size_t i = 24; i < c.grains.size(); ++i) {
    EXPECT_GE(c.grains[i].rho_rstar, 45.0);
    EXPECT_LE(c.grains[i].rho_rstar, 55.0);
    EXPECT_GE(*c.grains[i].z_rstar, 0.5);
    EXPECT_LE(*c.grains[i].z_rstar, 2.0);
  }
  EXPECT_NEAR(c.grains[34].grain.radius_um, 1.0, 1e-12);
  const Config again = parseConfig(kSeeds, "s.toml");
  EXPECT_EQ(again.grains[30].rho_rstar, c.grains[30].rho_rstar);
  // The dump keeps the seeds, not the expanded grains: re-parsing gives the same grains.
  const Config dumped = parseConfig(effectiveToml(c), "d.toml");
  ASSERT_EQ(dumped.grains.size(), c.grains.size());
  EXPECT_EQ(dumped.grains[30].rho_rstar, c.grains[30].rho_rstar);
  EXPECT_EQ(dumped.cells, c.cells);
}

TEST(ConfigSeeds, OneQStarPerRadius) {
  const std::string seeds = R"(
[[seeds]]
rho_rstar = [45.0, 50.0]
tau = [0.1, 1.0]
n_tau = 2
radius_um = [0.5, 4.0]
q_star = [2.6, 2.1]
)";
  const Config c = parseConfig(seeds, "q.toml");
  ASSERT_EQ(c.grains.size(), 4u);
  EXPECT_DOUBLE_EQ(c.grains[0].grain.q_star, 2.6);
  EXPECT_DOUBLE_EQ(c.grains[3].grain.q_star, 2.1);
  EXPECT_DOUBLE_EQ(c.grains[3].grain.radius_um, 4.0);
  const Config dumped = parseConfig(effectiveToml(c), "d.toml");
  EXPECT_DOUBLE_EQ(dumped.grains[1].grain.q_star, 2.6);
  try {
    parseConfig(R"(
[[seeds]]
rho_rstar = [45.0, 50.0]
tau = [0.1, 1.0]
radius_um = [0.5, 4.0]
q_star = [2.6]
)", "q.toml");
    ADD_FAILURE() << "a q_star list shorter than radius_um was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one <Q>* per grain radius (2 radii)"), std::string::npos)
        << e.what();
  }
}

TEST(ConfigAnalysis, LevelsAndSublimationKeys) {
  const Config d = parseConfig(std::string(kSeeds), "a.toml");
  EXPECT_EQ(d.analysis.temperature_levels_k, (std::vector<double>{1000.0, 1300.0}));
  EXPECT_EQ(d.events.sublimation_temperature_k, 0.0);
  const Config c = parseConfig(std::string(kSeeds) +
                                   "[analysis]\ntemperature_levels_k = [900, 1450.5]\n"
                                   "[events]\nsublimation_temperature_k = 1500\n",
                               "a.toml");
  EXPECT_EQ(c.analysis.temperature_levels_k, (std::vector<double>{900.0, 1450.5}));
  EXPECT_EQ(c.events.sublimation_temperature_k, 1500.0);
  const Config dumped = parseConfig(effectiveToml(c), "d.toml");
  EXPECT_EQ(dumped.analysis.temperature_levels_k, c.analysis.temperature_levels_k);
  EXPECT_EQ(dumped.events.sublimation_temperature_k, 1500.0);
}

TEST(ConfigSeeds, BadSeedsAreRejected) {
  EXPECT_NE(errorOf("[[seeds]]\nrho_rstar = [45, 50]\n").find("z_rstar, z_au or tau"), std::string::npos);
  EXPECT_NE(errorOf("[[seeds]]\nrho_rstar = [50, 45]\ntau = [0.1, 1]\n").find("min <= max"),
            std::string::npos);
  EXPECT_NE(errorOf("[[seeds]]\nkind = \"random\"\nrho_rstar = [45, 50]\ntau = [0.1, 1]\n").find("n >= 1"),
            std::string::npos);
  EXPECT_NE(errorOf("[[seeds]]\nrho_rstar = [45, 50]\ntau = [0.1, 1]\ncells = true\n").find("2 x 2"),
            std::string::npos);
  EXPECT_NE(errorOf("[[seeds]]\nrho_rstar = [45, 50]\ntau = [0.1, 1]\nspin = 1\n").find("seeds[0].spin"),
            std::string::npos);
}

TEST(ConfigVariants, ParsedWithOverrides) {
  const Config c = parseConfig(std::string(kMinimal) +
                                   "[[variants]]\nname = \"radial\"\n[[variants]]\nname = \"off\"\n"
                                   "set = [\"radiation.mode=off\"]\n",
                               "v.toml");
  ASSERT_EQ(c.variants.size(), 2u);
  EXPECT_EQ(c.variants[1].overrides, std::vector<std::string>{"radiation.mode=off"});
  EXPECT_NE(errorOf(std::string(kMinimal) + "[[variants]]\nname = \"a\"\n[[variants]]\nname = \"a\"\n")
                .find("duplicate"),
            std::string::npos);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

// [radfield] spectral keys: defaults, the .lnk resolved against the config's folder, range
// checks naming the key, and the effective configuration dumping every key.
TEST(Config, RadfieldSpectralKeys) {
  const Config c = parseConfig(kMinimal, "/a/b/inputs/test.toml");  // the data folder's olivine
  EXPECT_EQ(c.radfield.spectral, "grey");
  EXPECT_EQ(c.radfield.n_bands, 6);
  EXPECT_EQ(c.radfield.scattering, "henyey_greenstein");
  EXPECT_DOUBLE_EQ(c.radfield.grain_radius_um, 2.0);
  EXPECT_EQ(c.radfield.optical_constants,
            test::sourceDir() + "/data/optical/ol-mg50-Dorschner1995.lnk");
  const Config b = parseConfig(std::string(kMinimal) +
                                   "[radfield]\nspectral = \"bands\"\nband_edges_um = [0.2, 2.0, 20.0]\n"
                                   "optical_constants = \"x/y.lnk\"\nscattering = \"isotropic\"\n",
                               "/d/t.toml");
  EXPECT_EQ(b.radfield.spectral, "bands");
  EXPECT_EQ(b.radfield.band_edges_um, (std::vector<double>{0.2, 2.0, 20.0}));
  EXPECT_EQ(b.radfield.optical_constants, "/d/x/y.lnk");
  const std::string dump = effectiveToml(b);
  for (const char* key : {"spectral = \"bands\"", "n_bands = ", "lambda_min_um = ", "lambda_max_um = ",
                          "band_edges_um = ", "grain_radius_um = ", "optical_constants = \"/d/x/y.lnk\"",
                          "scattering = \"isotropic\""})
    EXPECT_NE(dump.find(key), std::string::npos) << key;
  EXPECT_NE(errorOf(kMinimal, {"radfield.spectral=\"colour\""}).find("spectral"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal, {"radfield.n_bands=0"}).find("n_bands"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal, {"radfield.lambda_max_um=0.05"}).find("lambda_max_um"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal, {"radfield.band_edges_um=[1.0, 0.5]"}).find("band_edges_um"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal, {"radfield.scattering=\"mie\""}).find("scattering"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal, {"radfield.band_count=4"}).find("band_count"), std::string::npos);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

// What `check` reads, `run` can write: the output names derived from levels are distinct, the
// labels printable, the start angle bounded, and no variant sets the one output path.
TEST(Config, LevelsThatGiveOneOutputNameAreRejected) {
  const std::string t = errorOf(std::string(kMinimal) +
                                "[analysis]\ntemperature_levels_k = [1000.5, 1000.5000001]\n");
  EXPECT_NE(t.find("analysis.temperature_levels_k"), std::string::npos) << t;
  EXPECT_NE(t.find("both give the output name time_above_1000p5K"), std::string::npos) << t;
  const std::string e = errorOf(std::string(kMinimal) + "[events]\ntau_levels = [0.1, 1, 0.1]\n");
  EXPECT_NE(e.find("events.tau_levels"), std::string::npos) << e;
  EXPECT_NE(e.find("levels 0.10000000000000001 and 0.10000000000000001 both give the output name tau_0p1"),
            std::string::npos)
      << e;
  EXPECT_EQ(errorOf(std::string(kMinimal) + "[analysis]\ntemperature_levels_k = [1000, 1000.5]\n"),
            "");
}

TEST(Config, LabelsAndVariantNamesWithControlCharactersAreRejected) {
  const std::string nul = errorOf("[[grains]]\nrho_rstar = 46\ntau = 0.1\nlabel = \"ab\\u0000cd\"\n");
  EXPECT_NE(nul.find("grains[0].label"), std::string::npos) << nul;
  EXPECT_NE(nul.find("found U+0000 at character 3"), std::string::npos) << nul;
  const std::string tab = errorOf(std::string(kMinimal) + "[[variants]]\nname = \"a\\u0007\"\n");
  EXPECT_NE(tab.find("found U+0007 at character 2"), std::string::npos) << tab;
  EXPECT_EQ(errorOf("[[grains]]\nrho_rstar = 46\ntau = 0.1\nlabel = \"rim τ = 1\"\n"), "");
}

TEST(Config, StartAnglesBeyondOneTurnAreRejected) {
  for (const char* phi : {"1e300", "-361", "400"}) {
    const std::string e =
        errorOf(std::string("[[grains]]\nrho_rstar = 46\ntau = 0.1\nphi_deg = ") + phi + "\n");
    EXPECT_NE(e.find("grains[0].phi_deg"), std::string::npos) << phi << ": " << e;
    EXPECT_NE(e.find("within ±360 degrees"), std::string::npos) << e;
  }
  const Config c = parseConfig("[[grains]]\nrho_rstar = 46\ntau = 0.1\nphi_deg = -360\n", "t.toml");
  EXPECT_DOUBLE_EQ(c.grains[0].phi_rad, -2.0 * 3.14159265358979323846);
}

TEST(Config, AVariantMayNotSetTheOutputPath) {
  const std::string e = errorOf(std::string(kMinimal) +
                                "[[variants]]\nname = \"v\"\nset = [\"output.path = \\\"x.nc\\\"\"]\n");
  EXPECT_NE(e.find("variants[0].set"), std::string::npos) << e;
  EXPECT_NE(e.find("variant \"v\" sets output.path"), std::string::npos) << e;
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

const char* kSpecies = R"(
[radfield]
spectral = "bands"
rim = "sublimation"
[[radfield.species]]
label = "big"
radius_um = 2.0
abundance = 0.555
[[radfield.species]]
label = "small"
radius_um = 0.1
abundance = 0.445
sublimation = "evaporation"
[[grains]]
rho_rstar = 46.0
z_rstar = 1.0
)";

// [[radfield.species]]: read in order, defaults filled, the optical constants radfield's, the
// effective configuration writes them back and parses again to the same species.
TEST(Config, RadfieldSpeciesAreReadAndWrittenBack) {
  const Config c = parseConfig(kSpecies, "test.toml");
  ASSERT_EQ(c.radfield.species.size(), 2u);
  EXPECT_EQ(c.radfield.species[0].label, "big");
  EXPECT_EQ(c.radfield.species[1].radius_um, 0.1);
  EXPECT_EQ(c.radfield.species[1].sublimation, "evaporation");
  EXPECT_EQ(c.radfield.species[0].t_sub_k, 1500.0);
  EXPECT_EQ(c.radfield.species[0].optical_constants, c.radfield.optical_constants);
  EXPECT_EQ(c.radfield.rim, "sublimation");
  const Config again = parseConfig(effectiveToml(c), "dump.toml");
  ASSERT_EQ(again.radfield.species.size(), 2u);
  EXPECT_EQ(again.radfield.species[1].abundance, 0.445);
  EXPECT_EQ(again.radfield.species[1].label, "small");
  EXPECT_EQ(effectiveToml(again).substr(effectiveToml(again).find("[radfield]")),
            effectiveToml(c).substr(effectiveToml(c).find("[radfield]")));
}

// Bad species fail naming the key: duplicate label or radius, a grey solve, an unknown key, a
// reservoir without the sublimation rim, no abundance at all.
TEST(Config, BadRadfieldSpeciesNameTheKey) {
  const std::string base(kSpecies);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  std::string e = errorOf(replaced("label = \"small\"", "label = \"big\""));
  EXPECT_NE(e.find("radfield.species[1].label"), std::string::npos) << e;
  e = errorOf(replaced("radius_um = 0.1", "radius_um = 2.0"));
  EXPECT_NE(e.find("radfield.species[1].radius_um"), std::string::npos) << e;
  e = errorOf(replaced("spectral = \"bands\"", "spectral = \"grey\""));
  EXPECT_NE(e.find("radfield.species"), std::string::npos) << e;
  EXPECT_NE(e.find("bands"), std::string::npos) << e;
  e = errorOf(replaced("abundance = 0.445", "abundance = 0.445\ncolour = 1"));
  EXPECT_NE(e.find("radfield.species[1].colour"), std::string::npos) << e;
  e = errorOf(replaced("rim = \"sublimation\"", "reservoir = \"unbounded\""));
  EXPECT_NE(e.find("radfield.reservoir"), std::string::npos) << e;
  std::string zero = replaced("abundance = 0.555", "abundance = 0.0");
  zero.replace(zero.find("abundance = 0.445"), 17, "abundance = 0.0");
  e = errorOf(zero);
  EXPECT_NE(e.find("abundance > 0"), std::string::npos) << e;
  e = errorOf(replaced("sublimation = \"evaporation\"", "sublimation = \"melting\""));
  EXPECT_NE(e.find("radfield.species[1].sublimation"), std::string::npos) << e;
  e = errorOf(replaced("label = \"small\"", "label = \"small grains\""));
  EXPECT_NE(e.find("radfield.species[1].label"), std::string::npos) << e;
}

}  // namespace
}  // namespace dustflow

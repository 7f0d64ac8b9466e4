// The term table (terms.hpp, term_entries.hpp): every entry is complete and consistent with itself.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "imutk/core/error.hpp"
#include "imutk/noise/model.hpp"
#include "imutk/noise/terms.hpp"
#include "imutk/noise/units.hpp"

namespace imutk::noise {
namespace {

TEST(TermTable, EntriesAreInTermOrderWithUniqueNames) {
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < term_table().size(); ++i) {
    const TermInfo& entry = term_table()[i];
    EXPECT_EQ(static_cast<std::size_t>(entry.id), i);
    EXPECT_TRUE(names.insert(entry.name).second) << entry.name;
    EXPECT_EQ(term_named(entry.name), entry.id);
    // A filter is listed with the term it shapes, which parse_terms requires.
    const std::string list = entry.shapes ? std::string(to_string(*entry.shapes)) + "," + std::string(entry.name)
                                          : std::string(entry.name);
    EXPECT_EQ(to_string(parse_terms(list)), list);
    EXPECT_FALSE(entry.parameters.empty()) << entry.name;
  }
  EXPECT_EQ(term_named("gauss_markov"), Term::GM);  // the legacy key of fit files
  EXPECT_FALSE(term_named("X"));
  EXPECT_EQ(to_string(TermSet::all()), term_names(","));
  EXPECT_EQ(to_string(TermSet::power_law()), "Q,N,B,K,R");
  EXPECT_EQ(TermSet(), TermSet::power_law());
}

// The two forms of each variance (from values for the model, from log-parameters for the fit) agree.
TEST(TermTable, ModelAndFitVariancesAgree) {
  for (const TermInfo& entry : term_table()) {
    if (!entry.variance) {
      ASSERT_TRUE(entry.shapes) << entry.name << ": only a filter has no variance of its own";
      EXPECT_EQ(info(*entry.shapes).filtered_by, entry.id);
      EXPECT_THROW((void)term_variance(entry.id, 1.0, 1.0), UsageError);
      continue;
    }
    const double values[] = {0.37, 12.0};
    double theta[] = {std::log(values[0]), std::log(values[1])};
    for (double tau : {0.01, 1.0, 30.0, 5000.0}) {
      const double model = entry.variance(values, tau, {});
      const double fitted = fit_variance<double>(entry.id, theta, tau, {});
      EXPECT_GT(model, 0.0) << entry.name;
      EXPECT_NEAR(fitted / model, 1.0, 1e-12) << entry.name << " at tau " << tau;
      EXPECT_DOUBLE_EQ(term_variance(entry.id, values[0], tau, values[1]), model);
    }
  }
}

// The filter shapes the term it filters in both forms, the same way.
TEST(TermTable, FilterShapesItsTermInBothForms) {
  const double n = 0.01, bandwidth = 5.0, tau0 = 0.01;
  NoiseModel model;
  model.set(Term::N, {{n, 0.0, ""}});
  model.set(Term::LP, {{bandwidth, 0.0, "Hz"}});
  model.sample_interval = tau0;
  const double theta[] = {std::log(n)};
  const double filter = std::log(filter_time_constant(bandwidth));
  for (double tau : {0.01, 0.04, 1.0}) {
    const double fitted = fit_variance<double>(Term::N, theta, tau, {tau0, &filter});
    EXPECT_NEAR(fitted / allan_variance(model, tau), 1.0, 1e-12);
  }
  EXPECT_LT(allan_variance(model, tau0), n * n / tau0);
}

TEST(TermTable, UnitsAndDatasheetUnitsCoverEveryParameter) {
  for (const TermInfo& entry : term_table()) {
    for (std::size_t p = 0; p < entry.parameters.size(); ++p)
      EXPECT_FALSE(native_units(entry.id, "deg/s", p).empty()) << entry.name << " " << p;
    const bool has_datasheet_units = entry.role != FitRole::filter;
    EXPECT_EQ(!convert(entry.id, {1.0, 0.0, ""}, Unit("deg/s")).empty(), has_datasheet_units) << entry.name;
    EXPECT_EQ(!convert(entry.id, {1.0, 0.0, ""}, Unit("g")).empty(), has_datasheet_units) << entry.name;
  }
  EXPECT_EQ(native_units(Term::GM, "deg/s", parameter::correlation_time), "s");
  EXPECT_EQ(native_units(Term::LP, "deg/s"), "Hz");
  EXPECT_EQ(info(Term::N).kalibr_key, "noise_density");
  EXPECT_EQ(info(Term::K).kalibr_key, "random_walk");
}

TEST(TermTable, ModelRefusesTheWrongNumberOfParameters) {
  NoiseModel model;
  EXPECT_THROW(model.set(Term::GM, {{0.1, 0.0, ""}}), UsageError);
  EXPECT_THROW(model.set(Term::N, {{0.1, 0.0, ""}, {1.0, 0.0, "s"}}), UsageError);
  model.set(Term::GM, {{0.1, 0.0, ""}, {1.0, 0.0, "s"}});
  EXPECT_DOUBLE_EQ(model.get(Term::GM, parameter::correlation_time)->value, 1.0);
  EXPECT_FALSE(model.get(Term::GM, 2));
  EXPECT_FALSE(model.get(Term::K));
}

TEST(TermTable, SinIsChosenInATermListOrLeftOut) {
  const TermChoice with = parse_term_choice("n, b,sin ,K");
  EXPECT_TRUE(with.sinusoids);
  EXPECT_EQ(to_string(with.terms), "N,B,K");
  const TermChoice without = parse_term_choice("N,B,K");
  EXPECT_FALSE(without.sinusoids);
  EXPECT_EQ(to_string(without.terms), "N,B,K");
  EXPECT_THROW((void)parse_term_choice("SIN"), UsageError);
  EXPECT_THROW((void)parse_term_choice("N,SINE"), UsageError);
  EXPECT_THROW((void)parse_terms("N,SIN"), UsageError);  // the table's list has no SIN (fit files' terms_tried)
}

}  // namespace
}  // namespace imutk::noise

// Named parameters reach the option fields they name, in every kind, and wrong names or values are
// refused with a message that helps.
#include <gtest/gtest.h>

#include <string>

#include "brink/error.hpp"
#include "brink/method.hpp"

namespace brink {
namespace {

std::string error_of(MethodOptions& o, std::string_view name, const ParameterValue& v) {
  try {
    set_parameter(o, name, v);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A value other than the default for each kind, written and read back through the registry.
TEST(Parameters, EveryParameterOfEveryMethodRoundTrips) {
  for (Method m : all_methods()) {
    ASSERT_FALSE(parameters(m).empty());
    bool has_threads = false;
    for (const ParameterInfo& p : parameters(m)) {
      MethodOptions o = default_options(m, 1.0);
      EXPECT_FALSE(p.description.empty()) << p.name;
      has_threads |= p.name == "threads";
      switch (p.kind) {
        case ParameterInfo::Kind::number:
          set_parameter(o, p.name, 0.625);
          EXPECT_EQ(std::get<double>(get_parameter(o, p.name)), 0.625) << method_name(m) << "." << p.name;
          set_parameter(o, p.name, std::string("0.375"));  // as a command line gives it
          EXPECT_EQ(std::get<double>(get_parameter(o, p.name)), 0.375);
          break;
        case ParameterInfo::Kind::integer:
          set_parameter(o, p.name, 3.0);
          EXPECT_EQ(std::get<double>(get_parameter(o, p.name)), 3.0);
          EXPECT_NE(error_of(o, p.name, 2.5).find("expects an integer"), std::string::npos);
          break;
        case ParameterInfo::Kind::flag: {
          const bool before = std::get<bool>(get_parameter(o, p.name));
          set_parameter(o, p.name, !before);
          EXPECT_EQ(std::get<bool>(get_parameter(o, p.name)), !before);
          set_parameter(o, p.name, std::string(before ? "true" : "false"));
          EXPECT_EQ(std::get<bool>(get_parameter(o, p.name)), before);
          break;
        }
        case ParameterInfo::Kind::choice:
          ASSERT_GE(p.choices.size(), 2u);
          for (const std::string& c : p.choices) {
            set_parameter(o, p.name, c);
            EXPECT_EQ(std::get<std::string>(get_parameter(o, p.name)), c);
          }
          EXPECT_NE(error_of(o, p.name, std::string("nonsense")).find(p.choices[0]), std::string::npos);
          break;
      }
    }
    EXPECT_TRUE(has_threads) << method_name(m);
  }
}

TEST(Parameters, ReachTheFieldsTheyName) {
  MethodOptions o = default_options(Method::hpr, 1.0);
  set_parameter(o, "gamma", 1.7);
  set_parameter(o, "flip", std::string("Spherical"));
  set_parameter(o, "cavity_viewpoints", false);
  const auto& d = std::get<DetectOptions>(o);
  EXPECT_EQ(d.gamma, 1.7);
  EXPECT_EQ(d.flip, FlipKind::spherical);
  EXPECT_FALSE(d.cavity_viewpoints);
  MethodOptions k = default_options(Method::marrone, 1.0);
  set_parameter(k, "kernel", std::string("cubic_spline"));
  set_parameter(k, "lambda_surface", 0.3);
  EXPECT_EQ(std::get<MarroneOptions>(k).kernel, SphKernel::cubic_spline);
  EXPECT_EQ(std::get<MarroneOptions>(k).lambda_surface, 0.3);
}

TEST(Parameters, UnknownNamesListTheValidOnes) {
  MethodOptions o = default_options(Method::marrone, 1.0);
  const std::string what = error_of(o, "lamda_surface", 0.2);
  EXPECT_EQ(what.rfind("marrone: unknown parameter 'lamda_surface' (valid: ", 0), 0u) << what;
  for (const ParameterInfo& p : parameters(Method::marrone)) EXPECT_NE(what.find(p.name), std::string::npos);
  EXPECT_THROW(get_parameter(o, "gamma"), InputError);  // HPR's, not Marrone's
}

TEST(Parameters, ValuesOfTheWrongKindAreRefused) {
  MethodOptions o = default_options(Method::hpr, 1.0);
  EXPECT_EQ(error_of(o, "gamma", std::string("1.3x")), "hpr: parameter gamma expects a number (got '1.3x')");
  EXPECT_NE(error_of(o, "gamma", true).find("expects a number"), std::string::npos);
  EXPECT_NE(error_of(o, "cavity_viewpoints", std::string("maybe")).find("expects true or false"),
            std::string::npos);
  EXPECT_NE(error_of(o, "flip", 2.0).find("expects a word"), std::string::npos);
  EXPECT_EQ(std::get<DetectOptions>(o).gamma, 1.3) << "a refused value changes nothing";
}

}  // namespace
}  // namespace brink

// The named options: units converted once (rho-relative ones times rho), ranges and kinds checked,
// every table row settable, names unknown to the table refused with the list.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "brink/error.hpp"
#include "brink/reconstruct.hpp"

namespace brink {
namespace {

TEST(ReconstructParameters, RhoUnitsAreConvertedOnce) {
  ReconstructOptions o{.rho = 2.0};
  set_reconstruct_parameter(o, "cell_size", 0.25);
  set_reconstruct_parameter(o, "kernel", std::string("0.75"));
  set_reconstruct_parameter(o, "offset", 0.1);  // a length: as given
  set_reconstruct_parameter(o, "normal_h", 3.0);
  set_reconstruct_parameter(o, "surface", std::string("imls"));
  set_reconstruct_parameter(o, "vertex_normals", true);
  set_reconstruct_parameter(o, "min_component", 4294967295.0);
  EXPECT_DOUBLE_EQ(*o.cell_size, 0.5);
  EXPECT_DOUBLE_EQ(*o.kernel, 1.5);
  EXPECT_DOUBLE_EQ(*o.offset, 0.1);
  EXPECT_DOUBLE_EQ(*o.normal_h, 3.0);
  EXPECT_EQ(*o.surface, SurfaceKind::imls);
  EXPECT_TRUE(o.vertex_normals);
  EXPECT_EQ(*o.min_component, 4294967295u);
}

TEST(ReconstructParameters, BadValuesAreRefusedNamingTheOption) {
  const auto refused = [](const std::string& name, const ParameterValue& v, const std::string& words) {
    ReconstructOptions o{.rho = 1.0};
    try {
      set_reconstruct_parameter(o, name, v);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("depth", 15.0, "depth must be in [1, 14]");
  refused("depth", 2.5, "depth expects an integer");
  refused("smooth", -1.0, "smooth must be in [0, 1000]");
  refused("decimate", 0.0, "decimate must be in [1e-06, 10] rho");
  refused("surface", std::string("marching"), "unknown value 'marching'");
  refused("cell_size", std::string("fine"), "expects a number");
  refused("cell_size", 0.0, "cell_size must be in");
  refused("cel_size", 0.5, "unknown option 'cel_size' (expected one of surface, curve_field, cell_size");
  ReconstructOptions unset;  // rho-relative before rho is known
  EXPECT_THROW(set_reconstruct_parameter(unset, "cell_size", 0.5), InputError);
}

TEST(ReconstructParameters, EveryRowIsSettableAndNamedOnce) {
  std::set<std::string> names, flags;
  for (const ReconstructParameter& p : reconstruct_parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_TRUE(flags.insert(p.flag).second) << p.flag;
    EXPECT_FALSE(p.help.empty()) << p.name;
    ReconstructOptions o{.rho = 1.0};
    using Kind = ParameterInfo::Kind;
    const ParameterValue v = p.kind == Kind::flag     ? ParameterValue(true)
                             : p.kind == Kind::choice ? ParameterValue(p.choices.back())
                                                      : ParameterValue(std::max(p.min, std::min(p.max, 1.0)));
    EXPECT_NO_THROW(set_reconstruct_parameter(o, p.name, v)) << p.name;
  }
}

}  // namespace
}  // namespace brink

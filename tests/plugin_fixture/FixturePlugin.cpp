// Test fixture: a plugin library whose plugins exercise the host's boundary
// (tests/unit/test_plugin_*.cpp). Not physics.
//
//   fixture_elastic           P = scale * mu (F - 1); A = scale * mu I (9x9)
//   fixture_throws_parameter  factory throws ParameterError on 'poisson_ratio'
//   fixture_throws_runtime    factory throws std::runtime_error
//   fixture_throws_int        factory throws an int (not a std::exception)
//   fixture_null              factory returns no object
//   fixture_law, fixture_scheme   one of each other kind
//   "Bad Name"                not snake_case: the host must skip it
#include <memory>
#include <stdexcept>

#include "rhizo/sdk/Plugin.h"

namespace {

class FixtureElastic final : public rhizo::ConstitutiveModel {
public:
  static rhizo::ParameterSchema schema() {
    return rhizo::ParameterSchema("Linear test material P = scale mu (F - 1)\nsecond line, not shown in lists")
        .required("shear_modulus", "shear modulus mu", rhizo::Range::greater_than(0.0), "Pa")
        .optional("scale", 1.0, "dimensionless scale factor", rhizo::Range::closed(0.0, 10.0), "-")
        .optional_integer("order", 2, "an integer parameter", rhizo::Range::closed(1, 4))
        .optional_flag("symmetric", true, "a flag")
        .choice("variant", "plain", {"plain", "fancy"}, "a choice");
  }
  explicit FixtureElastic(const rhizo::Parameters& p) : k_(p.real("scale") * p.real("shear_modulus")) {}

  std::vector<rhizo::StateVariable> state_variables() const override { return {{"counter", 1, "update count"}}; }

  rhizo::Status update(const rhizo::MaterialInput& in, rhizo::ConstStateView old_state, rhizo::StateView new_state,
                       rhizo::MaterialOutput& out) const override {
    out.P = k_ * (in.F - rhizo::Mat3::Identity());
    out.A = k_ * rhizo::Mat9::Identity();
    new_state[0] = old_state[0] + 1.0;
    return rhizo::Status::ok;
  }

private:
  double k_;
};

class FixtureLaw final : public rhizo::InterfaceLaw {
public:
  rhizo::Status update(const rhizo::InterfacePointInput& in, rhizo::ConstStateView, rhizo::StateView,
                       rhizo::InterfaceResponse& out) const override {
    out.normal_pressure = in.normal_gap < 0.0 ? -in.normal_penalty * in.normal_gap : 0.0;
    return rhizo::Status::ok;
  }
};

class FixtureScheme final : public rhizo::ContactScheme {
public:
  bool supports(rhizo::Geometry) const override { return true; }
  void pair(const rhizo::ContactSurfaces&, int, rhizo::ContactPairing& pairing) const override { pairing.facet = -1; }
  bool kinematics(const rhizo::ContactSurfaces&, int, const rhizo::ContactPairing&,
                  rhizo::ContactKinematics&) const override {
    return false;
  }
};

std::unique_ptr<rhizo::ConstitutiveModel> throws_parameter(const rhizo::Parameters&) {
  throw rhizo::ParameterError("poisson_ratio", "poisson_ratio must be below 0.5 for this fixture");
}
std::unique_ptr<rhizo::ConstitutiveModel> throws_runtime(const rhizo::Parameters&) {
  throw std::runtime_error("fixture: the factory failed");
}
std::unique_ptr<rhizo::ConstitutiveModel> throws_int(const rhizo::Parameters&) { throw 42; }

void register_fixture(rhizo::Registrar& r) {
  r.add_material("fixture_elastic", FixtureElastic::schema(),
                 [](const rhizo::Parameters& p) { return std::make_unique<FixtureElastic>(p); });
  r.add_material("fixture_throws_parameter", rhizo::ParameterSchema("throws ParameterError"), throws_parameter);
  r.add_material("fixture_throws_runtime", rhizo::ParameterSchema("throws std::runtime_error"), throws_runtime);
  r.add_material("fixture_throws_int", rhizo::ParameterSchema("throws an int"), throws_int);
  r.add_material("fixture_null", rhizo::ParameterSchema("returns no object"),
                 [](const rhizo::Parameters&) { return std::unique_ptr<rhizo::ConstitutiveModel>(); });
  r.add_interface_law("fixture_law", rhizo::ParameterSchema("penalty-only test law"),
                      [](const rhizo::Parameters&) { return std::make_unique<FixtureLaw>(); });
  r.add_contact_scheme("fixture_scheme", rhizo::ParameterSchema("test scheme without points"),
                       [](const rhizo::Parameters&) { return std::make_unique<FixtureScheme>(); });
  r.add_material("Bad Name", rhizo::ParameterSchema("not snake_case"),
                 [](const rhizo::Parameters& p) { return std::make_unique<FixtureElastic>(p); });
}

}  // namespace

RHIZO_PLUGIN(register_fixture)

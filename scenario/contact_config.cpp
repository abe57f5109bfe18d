#include "scenario/contact_config.hpp"

#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"

namespace vti::scenario {

mbs::WheelsetContactSetup contact_setup_from_scenario(const Scenario& s,
                                                      const mbs::VehicleParams& vehicle) {
  mbs::WheelsetContactSetup setup;
  setup.normal = s.choice("contact.normal", {"semi_hertz", "hertz"}, "semi_hertz") == "hertz"
                     ? mbs::NormalMethod::hertz
                     : mbs::NormalMethod::semi_hertz;
  const std::string tangential =
      s.choice("contact.tangential", {"fastsim_strip", "fastsim_3flex", "strip_theory", "she"}, "fastsim_3flex");
  setup.tangential = tangential == "she"             ? mbs::TangentialMethod::she
                     : tangential == "fastsim_3flex" ? mbs::TangentialMethod::fastsim_3flex
                     : tangential == "strip_theory"  ? mbs::TangentialMethod::strip_theory
                                                     : mbs::TangentialMethod::fastsim_strip;
  setup.resolution = s.choice("contact.resolution", {"standard", "fine"}, "standard") == "fine"
                         ? mbs::ContactResolution::fine
                         : mbs::ContactResolution::standard;
  setup.material.friction = s.non_negative("contact.friction", 0.3);
  if (setup.material.friction > 1.0) s.fail("contact.friction", "a coefficient between 0 and 1");
  double inclination = s.number("contact.rail_inclination", 0.025);
  if (!(inclination >= 0 && inclination < 0.1))
    s.fail("contact.rail_inclination", "an angle in rad between 0 and 0.1 (1:40 = 0.025)");
  double gauge = s.positive("contact.gauge_m", 1.435);
  if (!(gauge > 1.0 && gauge < 2.0)) s.fail("contact.gauge_m", "a track gauge in m, e.g. 1.435");

  setup.wheel_profile = mbs::s1002_wheel_profile();
  setup.nominal_radius_m = vehicle.wheel_nominal_radius_m;
  setup.back_to_back_m = vehicle.wheel_back_to_back_m;
  for (int side = 0; side < 2; ++side)
    setup.rails[side].push_back(
        mbs::RailPlacement::at_gauge(mbs::rail_60e1_profile(), inclination, gauge));
  return setup;
}

}  // namespace vti::scenario

#pragma once
// The refined tangent track of the subcycling and rotary-scaling tests: 0.12 m rail elements
// and a 1.2 cm zone of ±0.06 m at mid-track (the short elements that set the unscaled step),
// with the subgrade.
#include "fe_track/track_params.hpp"

namespace vti::test {

inline fe::TrackParams refined_track(double length_m) {
  fe::TrackParams p;
  p.length_m = length_m;
  p.mesh.element_length_m = 0.12;
  p.mesh.refined_halfwidth_m = 0.06;
  p.mesh.refined_element_length_m = 0.012;
  p.subgrade.enabled = true;
  return p;
}

}  // namespace vti::test

#pragma once
// A contact patch cut into lateral strips (docs/PHYSICS.md §4, semi-Hertzian method): what the
// normal problem (semi_hertz.cpp, or hertz.cpp as one ellipse) hands to the tangential one
// (fastsim_strip.cpp, shen_hedrick_elkins.cpp). Every strip has a semi-elliptic pressure
// p(x) = p0 sqrt(1 - x²/a²) along rolling over -a <= x <= a.
#include <vector>

namespace vti::mbs {

struct ContactStrip {
  double y_m = 0;      // lateral position in the contact plane, relative to the patch centre
  double width_m = 0;
  double a_m = 0;      // longitudinal half-length
  double p0_Pa = 0;    // peak pressure of the strip
  int sample = -1;     // the interpenetration sample it came from (-1: none, e.g. Hertz)
};

struct PatchStrips {
  std::vector<ContactStrip> strips;
  double normal_force_N = 0;
  // Equivalent ellipse for the creep coefficients and FastSim flexibilities.
  double a_m = 0, b_m = 0;
  // Lateral extent of the loaded strips (semi-Hertz: where h > 0), the patch's 2b.
  double loaded_width_m = 0;
};

}  // namespace vti::mbs

#pragma once
// Contact regions of one wheel on one rail (docs/PHYSICS.md §4, "Several patches"): the runs of
// positive undeformed interpenetration, merged by the stated rule, each with its neighbouring
// samples (where the interpenetration crosses zero). What the patch code takes.
//
// Two searches give the same regions, sample for sample and bit for bit:
//  - find_contact_regions_reference: every wheel sample over the rail (interpenetration()), then
//    the runs and the merging rule over that list;
//  - find_contact_regions: the same samples, but a block of WheelSamples::kBlock wheel samples
//    is skipped when a bound proves none of them can touch: from the block's lateral and height
//    range (e increasing, h within its block range) the rigid map gives an interval of η and a
//    lowest z; the rail is nowhere higher over that interval than its highest grid point
//    (RailShape::block_max_z_m); if that lies below the lowest z (with 1 nm for rounding), no
//    sample of the block is in contact. The bound needs no slope limit, so steep flanks are only
//    skipped less often. Skipped samples are never needed except as the zero-crossing
//    neighbours of a region (evaluated one by one) and between two regions that might merge
//    (re-evaluated, as interpenetration() keeps them, where the rule has to look at them).
// Check rails (searched sideways over every sample) take the reference search.
//
// find_contact_regions_resampled (the standard resolution, docs/PHYSICS.md §4, "Discretisation"):
// the same regions with their ends on the same fine samples, but each region's interior thinned
// to about strips_per_patch samples, so a patch is cut into a number of strips set by its own
// width, not by the grid. The search looks at every kCoarseStep_m of the wheel, walks sample by
// sample from a coarse sample in contact to the region's two ends, and searches finely around a
// coarse local maximum of d less than kNarrowReach_m below zero (a region narrower than the
// coarse step between two coarse samples out of contact). Kept per region: its first and last
// sample in contact, every step-th one between, and its deepest sample (found uphill from the
// deepest of those), so the region's ends, zero crossings and depth are the fine search's. Not
// seen: a dip out of contact narrower than the coarse step inside a region (the fine search
// would merge it by the rule unless deeper than the region).
#include <cstddef>
#include <vector>

#include "mbs/contact/contact_geometry.hpp"

namespace vti::mbs {

// Region r: samples[begin, end) hold it with its neighbours; [j0, j1) is the region itself
// (begin < j0 when it has a neighbour before it, j1 < end when it has one after it).
struct ContactRegion {
  std::size_t begin = 0, j0 = 0, j1 = 0, end = 0;
};
struct ContactRegions {
  std::vector<GapSample> samples;
  std::vector<ContactRegion> regions;
  // Largest vertical interpenetration over the samples interpenetration() keeps (first touch of
  // the load-driven search); the reference search only, NaN from the fast one.
  double deepest_m = 0;
};

void find_contact_regions_reference(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose,
                                    double merge_gap_m, ContactRegions& out);
void find_contact_regions(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose,
                          double merge_gap_m, ContactRegions& out);

// 0.8 mm between coarse samples; 1 mm: how far below zero a coarse local maximum of d can lie
// with a region between it and its coarse neighbours. d'' is at most ~2400 1/m (S1002's flange
// root against 60E1's gauge corner, curvatures ~70 1/m each, on a 70° flank: times
// (1 + tan²70°)^3/2), so d rises at most 0.2 mm above a coarse sample within 0.4 mm of it.
constexpr double kCoarseStep_m = 0.8e-3, kNarrowReach_m = 1e-3;
//
// Warm start (docs/PHYSICS.md §4, "Warm start"): in a time loop the patches move by micrometres
// per call, so the coarse scan can be limited to a window of wheel blocks [block_lo, block_hi]
// set by an earlier call. The window is only a hint: it is used when the block bound proves every
// wheel sample in the blocks outside it, and in its two outermost blocks on either side, clear
// of the rail (block_range_bound over halved block ranges down to single blocks, with the rail's
// highest grid point over the interval). Then nothing outside can be in contact, and every
// coarse or fine sample either scan looks at near the window's edge is clear in both (a coarse
// sample's fine search reaches less than one block, as the stride is at most kBlock), so the
// regions are the full scan's, sample for sample and bit for bit. Otherwise (no window yet, a
// patch coming up outside it, a jump, another rail) the full scan runs, and `next` receives a
// new window: from the first to the last block the bound cannot show kWarmClearance_m clear,
// kWarmMarginBlocks more on either side (or, when every block is that clear, a window that
// asks the next call to prove the whole wheel clear: no region, no scan). A window that was
// used is passed on unchanged.
struct SearchWindow {
  bool valid = false;
  // clear: no block was within kWarmClearance_m of the rail (a wheel off this rail): the next
  // call proves the whole wheel clear and returns no region without scanning.
  bool clear = false;
  std::size_t block_lo = 0, block_hi = 0;
};
// 20 µm: blocks that close can touch after a few steps; 2 blocks: the two the next call proves.
constexpr double kWarmClearance_m = 20e-6;
constexpr std::size_t kWarmMarginBlocks = 2;
struct WarmStartUse {
  bool windowed = false;  // the window was proven and used (else the full scan ran)
};
void find_contact_regions_resampled(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose,
                                    double merge_gap_m, int strips_per_patch, ContactRegions& out,
                                    const SearchWindow* warm = nullptr, SearchWindow* next = nullptr,
                                    WarmStartUse* use = nullptr);

}  // namespace vti::mbs

#include "mbs/contact/contact_region_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vti::mbs {

namespace {

// Patch merging rule (docs/PHYSICS.md §4, "Several patches"): the region [j0, j1) of positive
// interpenetration takes in the next region on the same rail while the gap between them is
// narrower than `merge_gap_m` along the rail surface AND its largest separation is smaller than
// the shallower region's depth. Such a gap is closed by the elastic approach of its neighbours
// (a dip shallower than the approach, narrower than a semi-axis): the two are one contact with a
// two-lobed pressure, which the strips of the semi-Hertzian method represent. Wider or deeper
// gaps keep the regions apart: two contacts, each with its own creepages at its own centre.
// Regions on different rails are never merged.
//
// The test for one gap: `between` runs from the last sample of the region so far to the first
// of the next one. Width along the rail surface (z + d) over the samples between.
bool gap_closes(std::span<const GapSample> between, double depth, double next_depth, double merge_gap_m) {
  double separation = 0, width = 0;
  for (std::size_t i = 1; i < between.size(); ++i) {
    if (i + 1 < between.size()) separation = std::max(separation, -between[i].d_m);
    const double de = between[i].eta_m - between[i - 1].eta_m;
    const double dzr = (between[i].z_m + between[i].d_m) - (between[i - 1].z_m + between[i - 1].d_m);
    width += std::sqrt(de * de + dzr * dzr);
  }
  return width < merge_gap_m && separation < std::min(depth, next_depth);
}

double depth_of(std::span<const GapSample> run) {
  double depth = 0;
  for (const auto& q : run) depth = std::max(depth, q.d_m);
  return depth;
}

// End of the region starting at [j0, j1) once the rule has taken in its neighbours.
std::size_t merged_region_end(const std::vector<GapSample>& gap, std::size_t j0, std::size_t j1, double merge_gap_m) {
  double depth = depth_of(std::span(gap).subspan(j0, j1 - j0));
  while (j1 < gap.size()) {
    std::size_t n0 = j1;
    while (n0 < gap.size() && gap[n0].d_m <= 0) ++n0;
    if (n0 == gap.size()) break;
    std::size_t n1 = n0;
    while (n1 < gap.size() && gap[n1].d_m > 0) ++n1;
    const double next_depth = depth_of(std::span(gap).subspan(n0, n1 - n0));
    if (!gap_closes(std::span(gap).subspan(j1 - 1, n0 - j1 + 2), depth, next_depth, merge_gap_m)) break;
    j1 = n1;
    depth = std::max(depth, next_depth);
  }
  return j1;
}

void append_region(std::span<const GapSample> gap, std::size_t j0, std::size_t j1, ContactRegions& out) {
  const std::size_t begin = j0 > 0 ? j0 - 1 : j0, end = j1 < gap.size() ? j1 + 1 : j1;
  const std::size_t at = out.samples.size();
  out.samples.insert(out.samples.end(), gap.begin() + begin, gap.begin() + end);
  out.regions.push_back({at, at + (j0 - begin), at + (j1 - begin), at + (end - begin)});
}

// Upper bound of d over the wheel samples of block b (those over the rail), or -inf when none
// of them can lie over the rail grid. The map is linear in (e, h): η = η0 + A cy e + B h,
// z = z0 - B cy e + A h with A = cos(ρw - ρr), B = sin(ρr - ρw) written with the map's own
// sines and cosines; over the block's box of (e, h) each term takes its extremes at the ends.
// Yaw moves each sample onto the silhouette (WheelOnRail): laterally by at most
// de = |h|max s sin ψ and upwards (h → h cos θ, never downwards) by at most dh = |h|max (1 - cos θ),
// s = sin θ the largest |dh/de tan ψ|, both over the block: the box is widened by them.
// What block_bound needs of the pose, worked out once per search instead of once per block (a
// dozen products each time; the tread's search looks at ~60 blocks).
struct BlockBoundPose {
  double A, B, eta_c, z_c, abs_tan_yaw, abs_sin_yaw;
  explicit BlockBoundPose(const WheelOnRail& m) {
    const RailGrid& g = *m.rail;
    A = m.cq * m.cr + m.sq * m.sr, B = m.sq * m.cr - m.cq * m.sr;
    const double dx = m.pose_eta - m.ox, dz = m.pose_z - m.oz;
    eta_c = g.origin_eta_m + m.cq * dx + m.sq * dz, z_c = g.origin_z_m - m.sq * dx + m.cq * dz;
    abs_tan_yaw = std::abs(m.tan_yaw), abs_sin_yaw = std::abs(m.sin_yaw);
  }
};

// The same over the blocks [b0, b1] together (the standard search's coarse scan). rail_points:
// the rail's highest point over the grid points the interval covers, not over their blocks of
// RailShape::kBlock points (tighter by up to a block's rise, 0.1 mm on the tread's slopes; the
// warm start's proof, which then clears blocks 3 mm from a patch; the scans keep the block bound
// and so their choice of samples).
double block_range_bound(const WheelOnRail& m, const BlockBoundPose& p, std::size_t b0, std::size_t b1,
                         bool rail_points = false) {
  constexpr double kRounding = 1e-9;  // m: far above the few 1e-16 m of rounding in the map
  const WheelSamples& w = *m.wheel;
  const RailGrid& g = *m.rail;
  const std::size_t first = b0 * WheelSamples::kBlock;
  const std::size_t last_j = std::min(w.e_m.size(), (b1 + 1) * WheelSamples::kBlock) - 1;
  const double A = p.A, B = p.B;
  const double e0 = w.e_m[first] * m.cy, e1 = w.e_m[last_j] * m.cy;  // e0 <= e1
  double h0 = w.block_h_min_m[b0], h1 = w.block_h_max_m[b0], max_slope = w.block_max_abs_slope[b0];
  if (b1 > b0) {  // the extremes over the blocks, from the tables (the same values as a loop)
    h0 = -w.minus_h_min_over_blocks.max(b0, b1);
    h1 = w.h_max_over_blocks.max(b0, b1);
    max_slope = w.abs_slope_over_blocks.max(b0, b1);
  }
  // The silhouette shift of this block's samples: sin θ = dh/de tan ψ (clamped as in the map) is
  // at most its largest slope times tan ψ, the radius at most its largest |h|.
  const double abs_h = std::max(std::abs(h0), std::abs(h1));
  const double st = std::min(0.99, max_slope * p.abs_tan_yaw);
  const double de = abs_h * st * p.abs_sin_yaw, dh = abs_h * (1 - std::sqrt(1 - st * st));
  const double widen = std::abs(A) * de + std::abs(B) * dh;
  const double eta_lo = p.eta_c + std::min(A * e0, A * e1) + std::min(B * h0, B * h1) - widen - kRounding;
  const double eta_hi = p.eta_c + std::max(A * e0, A * e1) + std::max(B * h0, B * h1) + widen + kRounding;
  const double z_lo = p.z_c + std::min(-B * e0, -B * e1) + std::min(A * h0, A * h1) - std::abs(B) * de -
                      (A < 0 ? -A * dh : 0.0) - kRounding;
  const double u_lo = (eta_lo - g.eta0_m) * m.inv_step, u_hi = (eta_hi - g.eta0_m) * m.inv_step;
  if (u_hi < 0 || u_lo > m.last) return -std::numeric_limits<double>::infinity();
  if (!(u_lo <= u_hi)) return std::numeric_limits<double>::quiet_NaN();  // NaN pose: no bound
  // Grid points [k_lo, k_hi] carry every interpolated height over the interval.
  const auto k_lo = static_cast<std::size_t>(std::max(0.0, std::floor(u_lo)));
  const auto k_hi = static_cast<std::size_t>(std::min<double>(m.last, std::floor(u_hi) + 1));
  const double z_rail = rail_points ? g.shape->max_z_over_points.max(k_lo, k_hi)
                                    : g.shape->max_z_over_blocks.max(k_lo / RailShape::kBlock, k_hi / RailShape::kBlock);
  return g.origin_z_m + z_rail - z_lo + kRounding;
}

double block_bound(const WheelOnRail& m, const BlockBoundPose& p, std::size_t b) { return block_range_bound(m, p, b, b); }

// True when the bound proves every sample of blocks [b0, b1] clear of the rail: the bound of the
// whole range, else of its two halves, down to single blocks (a range's bound is never below the
// bound of a part of it: its intervals contain the part's). Stops at the first block it cannot clear.
bool blocks_clear(const WheelOnRail& m, const BlockBoundPose& p, std::size_t b0, std::size_t b1) {
  if (b0 > b1) return true;
  if (block_range_bound(m, p, b0, b1, true) <= 0) return true;  // NaN: not proven
  if (b0 == b1) return false;
  const std::size_t mid = b0 + (b1 - b0) / 2;
  return blocks_clear(m, p, b0, mid) && blocks_clear(m, p, mid + 1, b1);
}

// The same for the blocks from `edge` outwards to `end` (either way), in chunks that double in
// width away from the edge: next to a patch a wide range's bound fails where a narrow one
// holds, far from it a wide one holds; ~2 log2(n) bounds instead of halving from the whole range.
bool blocks_clear_outwards(const WheelOnRail& m, const BlockBoundPose& p, std::size_t edge, std::size_t end) {
  std::size_t width = 2;
  if (end <= edge) {  // downwards: [end, edge]
    for (std::size_t hi = edge;; width *= 2) {
      const std::size_t lo = hi + 1 - end > width ? hi + 1 - width : end;
      if (!blocks_clear(m, p, lo, hi)) return false;
      if (lo == end) return true;
      hi = lo - 1;
    }
  }
  for (std::size_t lo = edge;; width *= 2) {  // upwards: [edge, end]
    const std::size_t hi = end + 1 - lo > width ? lo + width - 1 : end;
    if (!blocks_clear(m, p, lo, hi)) return false;
    if (hi == end) return true;
    lo = hi + 1;
  }
}

// The samples interpenetration() keeps from a to b (both included): a run of samples farther
// than kFarGap_m from the rail by its two ends only.
void kept_between(const WheelOnRail& map, const GapSample& a, const GapSample& b, std::vector<GapSample>& between) {
  between.clear();
  between.push_back(a);
  FarGapThinning thin;
  GapSample s;
  for (std::size_t i = a.wheel_index + 1; i < static_cast<std::size_t>(b.wheel_index); ++i)
    if (map.sample(i, s)) thin.add(s, between);
  thin.finish(between);
  between.push_back(b);
}

}  // namespace

void find_contact_regions_reference(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose,
                                    double merge_gap_m, ContactRegions& out) {
  out.samples.clear();
  out.regions.clear();
  thread_local std::vector<GapSample> gap;
  interpenetration(wheel, rail, pose, gap);
  double deepest = -1e9;
  for (const auto& q : gap) deepest = std::max(deepest, q.d_m);
  out.deepest_m = deepest;
  std::size_t j = 0;
  while (j < gap.size()) {
    if (gap[j].d_m <= 0) {
      ++j;
      continue;
    }
    std::size_t e = j;
    while (e < gap.size() && gap[e].d_m > 0) ++e;
    e = merged_region_end(gap, j, e, merge_gap_m);
    append_region(gap, j, e, out);
    j = e;
  }
}

void find_contact_regions(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose, double merge_gap_m,
                          ContactRegions& out) {
  if (rail.search_rotation_rad != 0 || wheel.block_h_min_m.empty() || rail.shape->block_max_z_m.empty())
    return find_contact_regions_reference(wheel, rail, pose, merge_gap_m, out);
  out.samples.clear();
  out.regions.clear();
  out.deepest_m = std::numeric_limits<double>::quiet_NaN();
  const WheelOnRail map(wheel, rail, pose);
  const BlockBoundPose bound_pose(map);

  // The runs of positive d over the samples over the rail, in order; each with the sample over
  // the rail just before and just after it (if any): interpenetration() keeps those two (a
  // sample next to one within kFarGap_m of the rail always is), so they are the runs' neighbours.
  struct Run {
    std::size_t first = 0, last = 0;  // into `run_samples`: [first, last)
    bool has_before = false, has_after = false;
    GapSample before, after;
  };
  thread_local std::vector<GapSample> run_samples;
  thread_local std::vector<Run> runs;
  run_samples.clear();
  runs.clear();
  GapSample q;
  bool open = false;
  std::size_t block = std::numeric_limits<std::size_t>::max();
  bool block_clear = false;
  for (std::size_t j = map.j_begin; j < map.j_end;) {
    if (!open) {
      if (j / WheelSamples::kBlock != block) {
        block = j / WheelSamples::kBlock;
        block_clear = block_bound(map, bound_pose, block) <= 0;
      }
      if (block_clear) {
        j = (block + 1) * WheelSamples::kBlock;
        continue;
      }
    }
    if (!map.sample(j++, q)) continue;
    if (std::isnan(q.d_m)) return find_contact_regions_reference(wheel, rail, pose, merge_gap_m, out);
    if (q.d_m > 0) {
      if (!open) {
        Run r;
        r.first = run_samples.size();
        for (std::size_t i = q.wheel_index; i-- > map.j_begin;)
          if (map.sample(i, r.before)) {
            r.has_before = true;
            break;
          }
        runs.push_back(r);
        open = true;
      }
      run_samples.push_back(q);
    } else if (open) {
      runs.back().last = run_samples.size();
      runs.back().has_after = true;
      runs.back().after = q;
      open = false;
    }
  }
  if (open) runs.back().last = run_samples.size();

  // Merging (gap_closes) needs the samples interpenetration() keeps between two runs. The width
  // along the rail is at least the lateral distance of the two runs' facing ends: wider than
  // the merge gap (with rounding), the rule cannot merge and they are not needed.
  thread_local std::vector<GapSample> between;
  const std::span<const GapSample> all(run_samples);
  for (std::size_t r = 0; r < runs.size();) {
    const std::size_t at = out.samples.size();
    if (runs[r].has_before) out.samples.push_back(runs[r].before);
    const std::size_t j0 = out.samples.size();
    out.samples.insert(out.samples.end(), all.begin() + runs[r].first, all.begin() + runs[r].last);
    double depth = depth_of(all.subspan(runs[r].first, runs[r].last - runs[r].first));
    std::size_t n = r + 1;
    for (; n < runs.size(); ++n) {
      const GapSample &a = run_samples[runs[n - 1].last - 1], &b = run_samples[runs[n].first];
      if (!(std::abs(b.eta_m - a.eta_m) < merge_gap_m * (1 + 1e-9) + 1e-12)) break;
      const double next_depth = depth_of(all.subspan(runs[n].first, runs[n].last - runs[n].first));
      kept_between(map, a, b, between);
      if (!gap_closes(between, depth, next_depth, merge_gap_m)) break;
      out.samples.insert(out.samples.end(), between.begin() + 1, between.end() - 1);
      out.samples.insert(out.samples.end(), all.begin() + runs[n].first, all.begin() + runs[n].last);
      depth = std::max(depth, next_depth);
    }
    const std::size_t j1 = out.samples.size();
    if (runs[n - 1].has_after) out.samples.push_back(runs[n - 1].after);
    out.regions.push_back({at, j0, j1, out.samples.size()});
    r = n;
  }
}

namespace {
void resampled_search(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose, double merge_gap_m,
                      int strips_per_patch, ContactRegions& out, const SearchWindow* warm, WarmStartUse* use) {
  out.samples.clear();
  out.regions.clear();
  out.deepest_m = std::numeric_limits<double>::quiet_NaN();
  const WheelOnRail map(wheel, rail, pose);
  const double spacing = wheel.e_m[1] - wheel.e_m[0];
  const auto stride = static_cast<std::size_t>(std::clamp(std::lround(kCoarseStep_m / spacing), 1L, 16L));

  // 1. Coarse samples at every stride-th wheel sample (fixed to the wheel); those beside the rail
  //    or in a cleared span break the adjacency. The bound is taken over spans of kSpanBlocks
  //    blocks (at this stride one block holds two coarse samples, which cost less than its bound).
  constexpr std::size_t kSpanBlocks = 4, kSpan = kSpanBlocks * WheelSamples::kBlock;
  const std::size_t blocks = wheel.block_h_min_m.size();
  const BlockBoundPose bound_pose(map);
  thread_local std::vector<GapSample> coarse;
  coarse.clear();
  GapSample q;
  std::size_t span = std::numeric_limits<std::size_t>::max();
  bool span_clear = false;
  // The warm start's window (contact_region_search.hpp, SearchWindow): the coarse scan over the
  // window's samples alone, if the blocks outside it and its two outer blocks on each side are
  // clear (none needed on a side where the window reaches the end of the wheel over the rail).
  std::size_t scan_begin = map.j_begin, scan_end = map.j_end;
  if (warm && warm->valid && warm->clear && map.j_end > map.j_begin &&
      blocks_clear(map, bound_pose, map.j_begin / WheelSamples::kBlock, (map.j_end - 1) / WheelSamples::kBlock)) {
    if (use) use->windowed = true;  // no sample can touch: what the full scan finds, no region
    return;
  }
  if (warm && warm->valid && !warm->clear && map.j_end > map.j_begin) {
    const std::size_t first_block = map.j_begin / WheelSamples::kBlock, last_block = (map.j_end - 1) / WheelSamples::kBlock;
    const std::size_t lo = std::max(warm->block_lo, first_block), hi = std::min(warm->block_hi, last_block);
    if (lo <= hi &&
        (lo == first_block || blocks_clear_outwards(map, bound_pose, std::min(lo + 1, last_block), first_block)) &&
        (hi == last_block || blocks_clear_outwards(map, bound_pose, std::max(hi, first_block + 1) - 1, last_block))) {
      scan_begin = std::max(map.j_begin, lo * WheelSamples::kBlock);
      scan_end = std::min(map.j_end, (hi + 1) * WheelSamples::kBlock);
      if (use) use->windowed = true;
    }
  }
  for (std::size_t j = (scan_begin + stride - 1) / stride * stride; j < scan_end; j += stride) {
    if (j / kSpan != span) {
      span = j / kSpan;
      const std::size_t b0 = span * kSpanBlocks, b1 = std::min(blocks - 1, b0 + kSpanBlocks - 1);
      span_clear = block_range_bound(map, bound_pose, b0, b1) <= 0;
    }
    if (span_clear) continue;
    if (!map.sample(j, q)) continue;
    if (std::isnan(q.d_m)) {
      if (use) use->windowed = false;
      return find_contact_regions_reference(wheel, rail, pose, merge_gap_m, out);
    }
    coarse.push_back(q);
  }

  // 2. Runs of positive d with their exact ends on the fine samples: from a sample in contact,
  //    walked sample by sample to the first one out of contact on either side (its neighbour).
  struct Run {
    std::size_t j0 = 0, j1 = 0;  // wheel samples [j0, j1) in contact
    bool has_before = false, has_after = false;
    GapSample before, after, first, last;
  };
  thread_local std::vector<Run> runs;
  runs.clear();
  // From the first and the last coarse sample of a run in contact, sample by sample outwards.
  auto walk = [&](const GapSample& first, const GapSample& last) {
    Run r;
    r.first = first, r.last = last;
    std::size_t j = first.wheel_index;
    for (GapSample s; j > map.j_begin && map.sample(j - 1, s);) {
      if (!(s.d_m > 0)) {
        r.before = s, r.has_before = true;
        break;
      }
      r.first = s;
      --j;
    }
    r.j0 = j;
    j = last.wheel_index + 1;
    for (GapSample s; j < map.j_end && map.sample(j, s); ++j) {
      if (!(s.d_m > 0)) {
        r.after = s, r.has_after = true;
        break;
      }
      r.last = s;
    }
    r.j1 = j;
    return r;
  };
  auto adjacent = [&](std::size_t i, std::size_t k) {
    return std::max(coarse[i].wheel_index, coarse[k].wheel_index) - std::min(coarse[i].wheel_index, coarse[k].wheel_index) ==
           static_cast<int>(stride);
  };
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    const std::size_t j = coarse[i].wheel_index;
    if (!runs.empty() && j < runs.back().j1) continue;  // inside the run found last
    if (coarse[i].d_m > 0) {
      std::size_t e = i;
      while (e + 1 < coarse.size() && adjacent(e, e + 1) && coarse[e + 1].d_m > 0) ++e;
      runs.push_back(walk(coarse[i], coarse[e]));
      continue;
    }
    // A region narrower than the coarse step can lie between two coarse samples out of contact:
    // its peak is then next to a coarse local maximum of d, which lies less than kNarrowReach_m
    // below zero (docs/PHYSICS.md §4, "Discretisation"). Those neighbourhoods are searched finely.
    if (!(coarse[i].d_m > -kNarrowReach_m)) continue;
    if (i > 0 && adjacent(i, i - 1) && coarse[i - 1].d_m > coarse[i].d_m) continue;
    if (i + 1 < coarse.size() && adjacent(i, i + 1) && coarse[i + 1].d_m > coarse[i].d_m) continue;
    const std::size_t lo = std::max<std::size_t>(map.j_begin, j + 1 > stride ? j + 1 - stride : 0);
    const std::size_t hi = std::min(map.j_end, j + stride);
    for (std::size_t f = lo; f < hi; ++f) {
      if (f == j || (!runs.empty() && f < runs.back().j1)) continue;
      if (map.sample(f, q) && q.d_m > 0) {
        runs.push_back(walk(q, q));
        f = runs.back().j1;
      }
    }
  }

  // 3. Each run resampled to about strips_per_patch samples (at least every fine sample of a
  //    narrow one), its ends and its deepest fine sample kept; merged by the rule as the fine
  //    search does, with every kept sample of the gap between.
  thread_local std::vector<GapSample> between, resampled;
  auto resample = [&](const Run& r) {
    resampled.clear();
    const std::size_t n = r.j1 - r.j0;
    const std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(double(n) / strips_per_patch)));
    resampled.push_back(r.first);
    for (std::size_t j = r.j0 + step; j + 1 < r.j1; j += step)
      if (map.sample(j, q)) resampled.push_back(q);
    if (r.j1 - r.j0 > 1) resampled.push_back(r.last);
    // The deepest sample: from the deepest resampled one uphill over the fine samples.
    std::size_t m = 0;
    for (std::size_t i = 1; i < resampled.size(); ++i)
      if (resampled[i].d_m > resampled[m].d_m) m = i;
    GapSample best = resampled[m];
    for (const int dir : {-1, 1}) {
      for (std::size_t j = best.wheel_index + dir; j >= r.j0 && j < r.j1 && map.sample(j, q) && q.d_m > best.d_m;
           j += dir)
        best = q;
    }
    if (best.wheel_index != resampled[m].wheel_index) {
      auto at = std::lower_bound(resampled.begin(), resampled.end(), best.wheel_index,
                                 [](const GapSample& a, int w) { return a.wheel_index < w; });
      if (at == resampled.end() || at->wheel_index != best.wheel_index) resampled.insert(at, best);
    }
    return best.d_m;
  };
  for (std::size_t r = 0; r < runs.size();) {
    const std::size_t at = out.samples.size();
    if (runs[r].has_before) out.samples.push_back(runs[r].before);
    const std::size_t j0 = out.samples.size();
    double depth = resample(runs[r]);
    out.samples.insert(out.samples.end(), resampled.begin(), resampled.end());
    std::size_t n = r + 1;
    for (; n < runs.size(); ++n) {
      const GapSample &a = runs[n - 1].last, &b = runs[n].first;
      if (!(std::abs(b.eta_m - a.eta_m) < merge_gap_m * (1 + 1e-9) + 1e-12)) break;
      const double next_depth = resample(runs[n]);
      kept_between(map, a, b, between);
      if (!gap_closes(between, depth, next_depth, merge_gap_m)) break;
      out.samples.insert(out.samples.end(), between.begin() + 1, between.end() - 1);
      out.samples.insert(out.samples.end(), resampled.begin(), resampled.end());
      depth = std::max(depth, next_depth);
    }
    const std::size_t j1 = out.samples.size();
    if (runs[n - 1].has_after) out.samples.push_back(runs[n - 1].after);
    out.regions.push_back({at, j0, j1, out.samples.size()});
    r = n;
  }
}

}  // namespace

void find_contact_regions_resampled(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose,
                                    double merge_gap_m, int strips_per_patch, ContactRegions& out,
                                    const SearchWindow* warm, SearchWindow* next, WarmStartUse* use) {
  if (use) use->windowed = false;
  if (next) next->valid = false;
  if (rail.search_rotation_rad != 0 || wheel.block_h_min_m.empty() || rail.shape->block_max_z_m.empty() ||
      wheel.e_m.size() < 2 || strips_per_patch < 1)
    return find_contact_regions(wheel, rail, pose, merge_gap_m, out);
  WarmStartUse used;
  resampled_search(wheel, rail, pose, merge_gap_m, strips_per_patch, out, warm, &used);
  if (use) *use = used;
  if (!next) return;
  if (used.windowed) {  // still proven: kept until it is not
    *next = *warm;
    return;
  }
  // A new window: the blocks the bound cannot show kWarmClearance_m clear of the rail, from the
  // first to the last, and two blocks more on either side (which the next call proves clear).
  const WheelOnRail map(wheel, rail, pose);
  if (!(map.j_end > map.j_begin)) return;
  const BlockBoundPose bound_pose(map);
  const std::size_t first_block = map.j_begin / WheelSamples::kBlock, last_block = (map.j_end - 1) / WheelSamples::kBlock;
  bool any = false;
  std::size_t lo = 0, hi = 0;
  for (std::size_t b = first_block; b <= last_block; ++b) {
    if (block_range_bound(map, bound_pose, b, b, true) <= -kWarmClearance_m) continue;
    if (!any) lo = b;
    hi = b, any = true;
  }
  next->valid = true;
  next->clear = !any;
  if (!any) return;
  next->block_lo = lo > first_block + kWarmMarginBlocks ? lo - kWarmMarginBlocks : first_block;
  next->block_hi = std::min(last_block, hi + kWarmMarginBlocks);
}

}  // namespace vti::mbs

// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file wrap_start.h
/// \ingroup PkgSphericalWaveletFitting
/// \brief A start for the fit that already has the object's parts: the cloud's
/// alpha wrap (CGAL's `alpha_wrap_3`, its point queries answered from a grid:
/// internal/alpha_wrap_points.h), mapped onto the sphere and resampled at the
/// facet directions of the icosahedral hierarchy.
///
/// \code
///   namespace SW = CGAL::Spherical_wavelet;
///   namespace SWP = SW::parameters;
///   // the wrap start, and the sphere's when no wrap has genus 0 or the start stays tangled
///   const auto fit = SW::fit_geodesic_dome_from_wrap(points, SWP::level(J));
///   // or the two steps by hand
///   const int start = SW::wrap_start_level(J);
///   const auto wrap = SW::compute_wrap_start(points, start);
///   auto dome = SW::fit_geodesic_dome(points, SWP::level(J).coarse_level(start).initial_nodes(wrap.nodes));
/// \endcode
///
/// A dome shrunk from a sphere closes over the gap between two parts (arms and
/// head, legs) at its coarse levels, and the finer levels keep that web
/// (doc/fitting.md §0). The alpha wrap of the cloud is a closed surface that
/// enters every gap wider than its alpha; it is parameterized on the sphere
/// without folds and with its area spread evenly (internal/spherical_parameterization.h),
/// so that a limb gets its share of the nodes. The fit then pulls these nodes
/// onto the points. The wrap's alpha is taken from the ladder 3/100 × 1.5^i of the
/// bounding-box diagonal (i = 0..3; the box of the points the fit keeps, without
/// its isolated outliers), from the largest value not above 2/3 of the cloud's
/// spacing (`Wrap_start::relative_spacing`) upwards, until the wrap's largest
/// component is a closed genus-0 surface with at least 95 % of the wrap's area, the
/// components nested in it included, around the object's inside: a smaller alpha
/// slips between the points of a sparse cloud and opens handles into it, or enters
/// through a gap in the sampling and carves the object out from inside, leaving a
/// shell around both sides of its surface (thin for its alpha, with less volume
/// than the next alpha's wrap: `solid_thickness`, `min_volume_ratio`); a smaller
/// alpha also costs more to compute. A stray point or a small cluster apart from the object
/// gets a small component of its own, left out, as is a shell left inside the object.
/// When no alpha holds and the sampling is uneven (`Wrap_start::spacing_spread`,
/// `internal::min_spacing_spread_to_fill`), the ladder is tried again from its
/// first alpha with points on the gaps of the sampling (internal/sampling_gaps.h;
/// `Wrap_start::gap_points`): where one part is sampled much more sparsely than
/// the rest, the small alphas slipped into it and the large ones lost the thin
/// parts.
///
/// The wraps (one to five of them, the fifth only to judge the fourth; two at a
/// time with `CGAL::Parallel_tag` and more than one thread, the larger alpha's
/// start then mapped onto the sphere while the smaller alpha is still wrapped)
/// and the map (sequential) add to the fit's time (benchmark/README.md, fitting
/// suite); results and where the start loses: doc/fitting.md §0.
#ifndef CGAL_SPHERICAL_WAVELET_WRAP_START_H
#define CGAL_SPHERICAL_WAVELET_WRAP_START_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/internal/alpha_wrap_points.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/sampling_gaps.h>
#include <CGAL/Spherical_wavelet/internal/spherical_parameterization.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_invoke.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFitting
 *  @{ */

/// Why a step of the alpha ladder was not taken, or that it was.
enum class Wrap_verdict {
  Taken,       ///< the start
  Not_closed,  ///< the wrap is empty or not a closed triangle mesh
  Handle,      ///< its largest component has a handle: the alpha slipped between the points
  Parts_apart, ///< its largest component, with those nested in it, has less than 95 % of its area
  Shell        ///< a shell around both sides of the surface, carved out from inside through a gap in the sampling
};

/// The verdict in a few words, as the tool prints it.
inline const char* wrap_verdict_name(Wrap_verdict v) {
  switch (v) {
  case Wrap_verdict::Taken: return "taken";
  case Wrap_verdict::Not_closed: return "not closed";
  case Wrap_verdict::Handle: return "a handle";
  case Wrap_verdict::Parts_apart: return "parts apart";
  case Wrap_verdict::Shell: return "a shell carved from inside";
  }
  return "";
}

/// One step of the alpha ladder, as `compute_wrap_start` judged it.
struct Wrap_ladder_step {
  double relative_alpha = 0;    ///< the wrap's alpha / bounding-box diagonal
  Wrap_verdict verdict = Wrap_verdict::Not_closed; ///< taken, or why not
  double thickness = 0;         ///< the largest component's volume / (area × alpha); 0 when not closed
  double next_volume_ratio = 0; ///< its volume / the next step's largest component's, when that was wrapped; else 0
  bool gaps_filled = false;     ///< wrapped with points added on the gaps of the sampling (`Wrap_start::gap_points`)
};

/// \brief The nodes of a start at one level, and the wrap they come from.
template <class K>
struct Wrap_start {
  int level = 0;                          ///< level of the nodes
  std::vector<typename K::Point_3> nodes; ///< F_level node positions, hierarchical order
  double alpha = 0;                       ///< the wrap's alpha, absolute
  double relative_alpha = 0;              ///< alpha / bounding-box diagonal
  std::size_t wrap_vertices = 0;          ///< vertices of the genus-0 wrap
  int attempts = 0;                       ///< steps judged up to the one taken (genus 0, around the inside), both ladders
  double relative_spacing = 0;            ///< 99th percentile of the distance to the 6th nearest point / diagonal
  std::size_t components_left_out = 0;    ///< wrap components left out: stray points apart from the object, shells inside it
  /// the spacing's spread: its 99th percentile over its median (the distance to the
  /// 6th nearest point); large where parts are sampled more sparsely than others
  double spacing_spread = 0;
  std::vector<Wrap_ladder_step> ladder;   ///< the steps judged, from the first tried to the one taken
  /// points added on the gaps of the sampling for a second ladder, when no step of
  /// the first held (at most one per cell of a hundredth of the diagonal, where
  /// the points leave the wrap's grid empty; 0: none)
  std::size_t gap_points = 0;
};

namespace internal {
/// The last step of the alpha ladder that can give the start, alpha 0.10 of the
/// diagonal; the next (0.15) is only wrapped to judge it (`min_volume_ratio`). At
/// 0.15 the wrap is a blob around the object. With the ladder up to it, the hands'
/// start is that blob (every smaller wrap is a shell carved from inside), and the
/// clean hand's mean error 0.26 % of the diagonal against 0.15 % from the sphere;
/// before the shell test the diplodocus with stray points (whose smaller wraps all
/// have handles) started from it too, with back p99 41.5 % against 8.8 % from the
/// sphere.
constexpr int last_ladder_step = 3;
/// The wrap's alpha, relative to the bounding-box diagonal, at step i = 0..`last_ladder_step`
/// of the ladder. It starts at 3/100: at 1/50 the wraps of most of the fitting
/// suite's sparser clouds opened handles (the costliest wraps, thrown away), and
/// where they held the fits from them were about as close to the points (doc/fitting.md §0).
inline double ladder_alpha(int i) { return 0.03 * std::pow(1.5, i); }
/// The share of a wrap's area that its largest component, with the components
/// nested in it, must have to serve as the start: a cluster apart from the object
/// has a small wrap of its own, while two parts of comparable size are not one
/// object the dome could take the shape of. A shell the wrap leaves inside the
/// object (a void it closed off) is nested in the start, and not fitted.
constexpr double min_wrap_share = 0.95;

/// A start (the wrap's largest component) encloses the object's inside when its
/// volume is at least this many alphas times its area; below it, it may be a
/// shell around both sides of the object's surface, which the alpha ball entered
/// through a gap in a sparse sampling and carved out from inside
/// (`min_volume_ratio` decides). The ratio falls as alpha grows (the object's
/// volume / area stays), so that a thin object's larger alphas fall below it
/// too, and are decided by `min_volume_ratio`. With these two values the fitting
/// suite's clean and noisy clouds keep the start they had without the test on
/// every row but homer's (now its second alpha) and the hands' (the sphere):
/// benchmark/README.md; test `WrapStart.AGapInTheSamplingDoesNotLetTheWrapIn`.
constexpr double solid_thickness = 0.45;
/// A start thinner than `solid_thickness` is taken for a shell carved from inside
/// when its volume is below this share of the next step's start's (the next alpha
/// no longer enters, and its start encloses the inside), while a thin object's
/// start has nearly the next one's volume. The start of a wrap carved from inside
/// folds: both sides of the surface are resampled onto each other.
constexpr double min_volume_ratio = 0.7;
/// The ladder is tried again with points on the gaps of the sampling
/// (internal/sampling_gaps.h) when none of its steps holds and the spacing's
/// 99th percentile is at least this many times its median: the sampling is
/// uneven. Where every part is sampled as sparsely (a fist of 1,197 vertices, a
/// spread of 2.0), the umbrellas join parts closer than the spacing, and the fit
/// from the sphere takes their shape; CGAL's bull with one vertex in 10 kept on
/// one half has a spread of 5.8 (the suite's `uneven` variant).
constexpr double min_spacing_spread_to_fill = 2.5;

/// The first step of `first`..`last` that `accept(step, at)` accepts, or -1.
/// `at(i)` is step i's result (i up to `reference`, at least `last`: the steps
/// after `last` are only looked at), computed once by `compute(i, result)` into
/// `results[i]`, so that `accept` may look at the next step's too. With `parallel`
/// and more than one thread available, a step not yet computed is computed
/// alongside the next (on the ladder the next costs less), and the next's task
/// then runs `ahead(i + 1, result)`, work that step will need if it is taken,
/// while the first is still computed: the outcome is the sequential one.
template <bool parallel, class Result, class Compute, class Accept, class Ahead = void (*)(int, Result&)>
int first_accepted_step(int first, int last, int reference, const Compute& compute, const Accept& accept,
                        std::vector<Result>& results, const Ahead& ahead = [](int, Result&) {}) {
  results.assign(std::size_t(reference + 1), Result());
  std::vector<char> done(std::size_t(reference + 1), 0);
  const auto at = [&](int i) -> const Result& {
    const std::size_t k = std::size_t(i);
    if (!done[k]) {
      bool pair = false;
#ifdef CGAL_LINKED_WITH_TBB
      pair = parallel && i < reference && !done[k + 1] && available_threads() > 1;
      if (pair) {
        tbb::parallel_invoke([&] { compute(i, results[k]); },
                             [&] {
                               compute(i + 1, results[k + 1]);
                               ahead(i + 1, results[k + 1]);
                             });
        done[k + 1] = 1;
      }
#endif
      if (!pair) compute(i, results[k]);
      done[k] = 1;
    }
    return results[k];
  };
  for (int i = first; i <= last; ++i)
    if (accept(i, at)) return i;
  return -1;
}

/// The most sweeps of the spherical map's descent (`parameterize_on_sphere`).
constexpr int default_descent_sweeps = 600;

/// `compute_wrap_start` on points `validate_point_cloud` accepted, in the caller's order.
/// With `parallel`, two alphas of the ladder are wrapped at a time. `descent_sweeps`:
/// at most this many sweeps of the spherical map's descent (`parameterize_on_sphere`).
/// `inliers_out`, when not null, receives the outlier test's inliers of `validated`.
template <bool parallel, class K>
Wrap_start<K> wrap_start_of_validated(const std::vector<Fit_point>& validated, int level,
                                      int descent_sweeps = default_descent_sweeps,
                                      std::vector<std::size_t>* inliers_out = nullptr) {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  // the distinct points only: alpha_wrap_3 overflows its stack on tens of
  // thousands of repeats of one position (a scanner's `0 0 0`)
  const Cloud_searcher search = Cloud_searcher::make(validated);
  // the grid's origin below: the lowest corner of the points' box
  double lo[3];
  for (int c = 0; c < 3; ++c) lo[c] = search.point(0)[c];
  for (std::size_t i = 0; i < search.size(); ++i)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], search.point(i)[c]);
  // The alphas are relative to the diagonal of the box of the points the fit
  // pulls with (`inliers`): stray points far from the object would widen the
  // box, and every alpha of the ladder with it.
  const double diag = [&] {
    std::vector<std::size_t> in = inliers<parallel>(validated, Fit_settings().outlier_ratio);
    double a[3], b[3];
    for (int c = 0; c < 3; ++c) a[c] = b[c] = validated[in[0]][std::size_t(c)];
    for (std::size_t i : in)
      for (int c = 0; c < 3; ++c) a[c] = std::min(a[c], validated[i][std::size_t(c)]), b[c] = std::max(b[c], validated[i][std::size_t(c)]);
    if (inliers_out) *inliers_out = std::move(in);
    return box_diagonal(a, b);
  }();
  // One point per cell of a grid of diag / 200, a sixth of the smallest alpha
  // tried: the wrap moves by less than a cell, the fit then pulls it onto every
  // point, and the wrap's cost and memory stay bounded on millions of points.
  std::vector<EK::Point_3> cloud;
  const double cell = diag / 200;
  const auto cell_of = [&](const Fit_point& p) {
    std::array<std::int64_t, 3> key{};
    for (int c = 0; c < 3; ++c) key[std::size_t(c)] = std::int64_t((p[c] - lo[c]) / cell);
    return key;
  };
  std::vector<std::array<std::int64_t, 3>> cells; // the cells of `cloud`, sorted
  {
    std::vector<std::pair<std::array<std::int64_t, 3>, std::size_t>> keyed(search.size());
    for (std::size_t i = 0; i < search.size(); ++i) keyed[i] = {cell_of(search.point(i)), i};
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < keyed.size(); ++i)
      if (i == 0 || keyed[i].first != keyed[i - 1].first) {
        const auto& p = search.point(keyed[i].second);
        cloud.emplace_back(p[0], p[1], p[2]);
        cells.push_back(keyed[i].first);
      }
  }

  Wrap_start<K> out;
  out.level = level;
  // The spacing: the 99th percentile of the distance from a point to its 6th
  // nearest (over at most 20,000 points spread through the cloud). An alpha
  // well below it slips between the samples and opens handles: the alpha tried
  // first is the largest of the ladder not above 2/3 of it.
  {
    const std::size_t stride = (search.size() + 19999) / 20000;
    std::vector<double> d;
    std::vector<std::size_t> nb;
    for (std::size_t i = 0; i < search.size(); i += stride) {
      search.k_nearest(search.point(i), 7, nb); // the point itself, then 6 others
      d.push_back(dist(search.point(i), search.point(nb.back())));
    }
    const std::size_t q = std::min(d.size() - 1, std::size_t(0.99 * double(d.size())));
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(q), d.end());
    out.relative_spacing = d[q] / diag;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.begin() + std::ptrdiff_t(q));
    out.spacing_spread = d[d.size() / 2] > 0 ? d[q] / d[d.size() / 2] : 0.0;
  }
  // The wrap at a relative alpha, kept when its largest component is a closed
  // genus-0 surface with, nested components included, at least `min_wrap_share`
  // of its area: the others wrap stray points or small clusters apart from the
  // object (a scanner's stray returns), each in a small component of its own;
  // were they refused, the ladder would climb to an alpha that swallows them
  // with the object's detail. Each step is wrapped once, by one task.
  struct Step_wrap {
    // Taken when the start is a closed genus-0 surface with its share of the area
    Wrap_verdict why = Wrap_verdict::Not_closed;
    Closed_mesh start;    // the largest component
    std::size_t apart = 0; // the components left out
    double volume = 0, area = 0; // of the largest component
    std::vector<Fit_point> nodes; // the start resampled on the hierarchy, when computed ahead
  };
  const auto wrap_at = [&](int step, Step_wrap& r) {
    CGAL::Surface_mesh<EK::Point_3> w;
    const double alpha = ladder_alpha(step) * diag;
    // offset alpha / 15, twice the manual's alpha / 30: fewer refinement steps, and
    // the fit pulls the nodes onto the points anyway
    alpha_wrap_points(cloud, alpha, alpha / 15, w);
    if (w.is_empty() || !CGAL::is_closed(w) || !CGAL::is_triangle_mesh(w)) return;
    Closed_mesh all;
    std::vector<std::size_t> index(w.number_of_vertices() + w.number_of_removed_vertices());
    for (auto v : w.vertices()) {
      index[v] = all.points.size();
      const auto& p = w.point(v);
      all.points.push_back({p.x(), p.y(), p.z()});
    }
    for (auto f : w.faces()) {
      std::array<std::size_t, 3> t{};
      std::size_t i = 0;
      for (auto v : CGAL::vertices_around_face(w.halfedge(f), w)) t[i++] = index[v];
      all.faces.push_back(t);
    }
    const Mesh_components cc = mesh_components(all);
    double total = 0;
    for (double a : cc.area) total += a;
    const std::size_t big = std::size_t(std::max_element(cc.area.begin(), cc.area.end()) - cc.area.begin());
    Closed_mesh& wrap = r.start;
    wrap = mesh_component(all, cc, big);
    r.area = cc.area[big];
    {
      const V3& o = wrap.points[0]; // the tetrahedra from a vertex: no cancellation far from the origin
      for (const auto& f : wrap.faces)
        r.volume += det(sub(wrap.points[f[0]], o), sub(wrap.points[f[1]], o), sub(wrap.points[f[2]], o)) / 6;
      r.volume = std::abs(r.volume);
    }
    // χ = V − E + F with E = 3F/2 on a closed triangle mesh
    r.why = Wrap_verdict::Handle;
    if (long(wrap.points.size()) - long(wrap.faces.size() / 2) != 2) return;
    r.apart = cc.area.size() - 1;
    // the area apart from the start, less the components nested in it (shells
    // the wrap leaves inside the object), tested largest first until it is small
    double outside = total - cc.area[big];
    std::vector<std::size_t> order(cc.area.size());
    for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cc.area[a] > cc.area[b]; });
    for (std::size_t c : order) {
      if (outside <= (1 - min_wrap_share) * total) break;
      if (c != big && inside_closed_mesh(wrap, all.points[cc.first_vertex[c]])) outside -= cc.area[c];
    }
    r.why = outside <= (1 - min_wrap_share) * total ? Wrap_verdict::Taken : Wrap_verdict::Parts_apart;
  };
  // A step that holds serves when its start encloses the solid: at least
  // `solid_thickness` alphas thick, or thinner (a thin object, or any object at a
  // large alpha) with at least `min_volume_ratio` of the next step's start's
  // volume; after the last step, the next is wrapped for that alone.
  const auto accept = [&](int step, const auto& at) {
    const Step_wrap& r = at(step);
    Wrap_ladder_step judged;
    judged.relative_alpha = ladder_alpha(step);
    judged.verdict = r.why;
    judged.thickness = r.area > 0 ? r.volume / (r.area * ladder_alpha(step) * diag) : 0.0;
    judged.gaps_filled = out.gap_points > 0;
    bool taken = r.why == Wrap_verdict::Taken;
    if (taken && judged.thickness < solid_thickness) {
      const Step_wrap& next = at(step + 1);
      judged.next_volume_ratio = next.volume > 0 ? r.volume / next.volume : 0.0;
      taken = r.volume >= min_volume_ratio * next.volume;
      if (!taken) judged.verdict = Wrap_verdict::Shell;
    }
    out.ladder.push_back(judged);
    return taken;
  };
  int first = 0;
  while (first < last_ladder_step && ladder_alpha(first + 1) <= out.relative_spacing / 1.5) ++first;
  // the start's map onto the sphere and its resampling, the sequential part
  const auto resampled = [&](const Closed_mesh& wrap) {
    const auto S = parameterize_on_sphere(wrap, descent_sweeps);
    return resample_on_hierarchy(wrap, S, Icosahedral_hierarchy(level), level);
  };
  // Two alphas at a time, the larger one's wrap ends first (it has fewer
  // vertices): its task then maps its start, which serves when the smaller alpha
  // is refused (a handle, a shell), as it mostly is when it costs the most.
  const auto ahead = [&](int step, Step_wrap& r) {
    if (step > last_ladder_step || r.why != Wrap_verdict::Taken) return; // never the start
    try {
      r.nodes = resampled(r.start);
    } catch (const Invalid_input&) {
      // left empty: mapped again, and thrown, if this step is taken
    }
  };
  std::vector<Step_wrap> steps;
  int step = first_accepted_step<parallel>(first, last_ladder_step, last_ladder_step + 1, wrap_at, accept, steps, ahead);
  if (step < 0 && out.spacing_spread >= min_spacing_spread_to_fill) {
    // The ladder again, on the points and points on the gaps of their sampling
    // (internal/sampling_gaps.h), every third of the smallest alpha (the first
    // sample in each cell of that size whose cell of the wrap's grid has no
    // point): where a part is sampled much more sparsely than the rest, a small
    // alpha slipped into the object there, and a large one lost the thin parts.
    std::vector<Fit_point> thinned;
    for (const auto& p : cloud) thinned.push_back({p.x(), p.y(), p.z()});
    const double step_gap = ladder_alpha(0) * diag / 3; // a hundredth of the diagonal: at most 101 cells an axis
    std::unordered_set<std::uint32_t> taken;
    std::vector<Fit_point> added;
    sampling_gap_points(Cloud_searcher::make(thinned), step_gap, [&](const Fit_point& p) {
      if (std::binary_search(cells.begin(), cells.end(), cell_of(p))) return;
      std::uint32_t key = 0;
      for (int c = 0; c < 3; ++c) key = key * 1024 + std::uint32_t(std::min(1023.0, (p[c] - lo[c]) / step_gap));
      if (taken.insert(key).second) added.push_back(p); // the first sample of its cell
    });
    for (const auto& p : added) cloud.emplace_back(p[0], p[1], p[2]);
    out.gap_points = added.size();
    // from the smallest alpha: the gaps that made the spacing large are filled
    if (out.gap_points > 0)
      step = first_accepted_step<parallel>(0, last_ladder_step, last_ladder_step + 1, wrap_at, accept, steps, ahead);
  }
  if (step < 0) {
    std::string judged;
    bool filled = false;
    for (const auto& s : out.ladder) {
      char a[96];
      std::snprintf(a, sizeof a, "%.4g", s.relative_alpha);
      const std::string sep = s.gaps_filled && !filled
                                  ? "; with " + std::to_string(out.gap_points) + " points on the gaps of the sampling, "
                                  : judged.empty() ? "" : ", ";
      filled = s.gaps_filled;
      judged += sep + a + ": " + wrap_verdict_name(s.verdict);
    }
    throw Invalid_input("compute_wrap_start: no alpha wrap of genus 0 around the object's inside (alpha of the diagonal " +
                        judged + "): the cloud has a handle or is too sparse");
  }
  const Closed_mesh& wrap = steps[std::size_t(step)].start;
  out.attempts = int(out.ladder.size());
  out.relative_alpha = ladder_alpha(step);
  out.alpha = out.relative_alpha * diag;
  out.wrap_vertices = wrap.points.size();
  out.components_left_out = steps[std::size_t(step)].apart;
  const std::vector<Fit_point>& ready = steps[std::size_t(step)].nodes;
  for (const auto& p : ready.empty() ? resampled(wrap) : ready) out.nodes.emplace_back(p[0], p[1], p[2]);
  return out;
}

/// How far the level-J surface of `nodes` is from the points `cloud[ids]`, both
/// ways: the 99th percentile of the distances from the points (at most 20,000,
/// spread through the list) to the surface, which a part the surface misses
/// raises, plus that of the distances from the surface (its vertices and facet
/// centroids) to the nearest point, which a web across a gap between parts
/// raises. Two fits of one cloud compare by it.
template <class Point>
double two_sided_p99(const std::vector<Point>& nodes, int J, const std::vector<Fit_point>& cloud,
                     const std::vector<std::size_t>& ids) {
  const Icosahedral_hierarchy h(J);
  std::vector<Fit_point> P;
  P.reserve(nodes.size());
  for (const auto& p : nodes) P.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  const auto V = surface_vertices_from_facet_values(h, J, P);
  const auto& F = h.facets(J);
  const Hierarchy_triangle_tree tree(h, J, V);
  const Triangle_grid grid(F, V);
  const auto p99 = [](std::vector<double>& d) {
    if (d.empty()) return 0.0;
    const std::size_t q = std::min(d.size() - 1, std::size_t(0.99 * double(d.size())));
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(q), d.end());
    return d[q];
  };
  std::vector<double> to_surface;
  const std::size_t stride = (ids.size() + 19999) / 20000;
  for (std::size_t i = 0; i < ids.size(); i += std::max<std::size_t>(1, stride)) {
    const Surface_hit t = nearest_surface_hit(grid, tree, F, V, cloud[ids[i]], -1);
    to_surface.push_back(norm(Fit_point{t.r[0], t.r[1], t.r[2]}));
  }
  const Cloud_searcher search = Cloud_searcher::make(cloud, ids);
  std::vector<double> to_points;
  to_points.reserve(V.size() + F.size());
  for (const auto& v : V) to_points.push_back(distance(v, search.point(search.nearest(v))));
  for (const auto& t : F) {
    const Fit_point c = mul(1.0 / 3, add(V[t[0]], add(V[t[1]], V[t[2]])));
    to_points.push_back(distance(c, search.point(search.nearest(c))));
  }
  return p99(to_surface) + p99(to_points);
}
} // namespace internal

/// \brief Computes a start for `fit_geodesic_dome` at `level` from the cloud's
/// alpha wrap (see the file's comment).
///
/// \tparam ConcurrencyTag `CGAL::Parallel_tag` wraps two alphas of the ladder at a
///   time when more than one thread is available (the result is the same as with
///   `CGAL::Sequential_tag`; the memory of two wraps)
/// \param points the cloud (any range; `point_map` names its points)
/// \param level the level of the start, 0..`maximum_supported_level`; pass it to
///   the fit as `coarse_level`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{CGAL's: the point of each element of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the start's nodes (pass them as `initial_nodes`) and its wrap
/// \throws Invalid_input for a cloud `validate_point_cloud` refuses, a level out
///   of range, when no alpha up to 3/100 × 1.5³ of the diagonal gives a genus-0
///   wrap around the object's inside, or when the wrap cannot be mapped onto the
///   sphere (its area is zero)
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = parameters::Default_named_parameters>
auto compute_wrap_start(const PointRange& points, int level,
                        const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using PointMap = typename CGAL::GetPointMap<PointRange, NamedParameters>::const_type;
  PointMap pmap = choose_parameter<PointMap>(get_parameter(np, CGAL::internal_np::point_map));
  using Point = typename boost::property_traits<PointMap>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;

  if (level < 0 || level > maximum_supported_level)
    throw Invalid_input("compute_wrap_start: level " + std::to_string(level) + " not in [0, " +
                        std::to_string(maximum_supported_level) + "]");
  return internal::wrap_start_of_validated<internal::is_parallel<ConcurrencyTag>(), K>(
      internal::validated_points(points, pmap), level);
}

/// \brief The level of the wrap start for a fit of finest level `finest_level`:
/// min(J, 4). Level 4 (5,120 nodes) gives every part of the fitting suite's
/// shapes its nodes; a finer start costs more descent on the wrap than the fit
/// from level 4 does.
inline int wrap_start_level(int finest_level) { return std::max(0, std::min(finest_level, 4)); }

/// Where a fitted dome started from.
enum class Fit_start {
  Sphere, ///< the enclosing sphere, coarse to fine from the icosahedron
  Wrap    ///< the cloud's alpha wrap (`compute_wrap_start`)
};

/// \brief The result of `fit_geodesic_dome_from_wrap`.
template <class K>
struct Wrap_fit {
  Fitted_dome<K> dome;              ///< the fitted dome
  Fit_start start = Fit_start::Wrap; ///< where `dome` started from
  Wrap_start<K> wrap;               ///< the wrap start; `nodes` empty when `compute_wrap_start` failed
  std::string sphere_reason;        ///< why `dome` started from the sphere; empty when from the wrap
};

/// \brief Fits the geodesic dome from the cloud's alpha wrap (`compute_wrap_start`
/// at `wrap_start_level(J)`), or from the sphere when that start cannot serve:
/// no alpha gives a genus-0 wrap around the object's inside (a cloud with a
/// handle, kitten; a fist sampled so sparsely that every wrap is carved out from
/// inside, CGAL's hand), or the start crosses itself and the smoothing the fit
/// untangles with does not undo it (a start resampled too coarsely across a narrow
/// gap, or both sides of a shell carved from inside resampled onto each other: the
/// fit tries again as it moves, but keeps what it cannot undo). Should the fit from the wrap
/// still end with crossing faces (`Fit_level_report::crossing_faces` of the
/// finest level), the fit from the sphere is run too, and the one with fewer
/// crossing faces kept (the wrap's on a tie). So it is when the start comes from
/// the wrap with points on the gaps of an uneven sampling (`Wrap_start::gap_points`),
/// which may join parts closer than the sparse part's spacing (a thumb to a fist):
/// on a tie of crossing faces, the fit nearer to the points both ways is kept (the
/// sum of the 99th percentiles of the distances from the points to the surface and
/// from the surface to the points).
///
/// The start has the object's parts already, so that a level between it and J is
/// a step to the finer ones: it ends when the nodes' mean step falls below
/// `step_tolerance` × 2^(J − j) of the diagonal, the step relative to its edge
/// length that ends level J, and sees a random subset of at most 3 points per
/// node (from the sphere, where the coarse levels grow the parts, every level
/// below J keeps 2e-4 and up to 16 points per node).
///
/// \tparam ConcurrencyTag as for `fit_geodesic_dome`, and for `compute_wrap_start`
/// \param points the cloud, read through `point_map`
/// \param np the named parameters of `fit_geodesic_dome()`, but for `initial_nodes`;
///   the visitor sees the levels of both fits when both are run. Those read here:
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{fitting_method}
///     \cgalParamDescription{must be `Fitting_method::Surface_attraction`}
///     \cgalParamType{`Fitting_method`}
///     \cgalParamDefault{`Fitting_method::Surface_attraction`}
///   \cgalParamNEnd
///   \cgalParamNBegin{level}
///     \cgalParamDescription{the dome level J}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`automatic_fit_level(n, Surface_attraction, points_per_node)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{points_per_node}
///     \cgalParamDescription{the ratio of the automatic level}
///     \cgalParamType{`double`, positive}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{coarse_to_fine}
///     \cgalParamDescription{`false` starts the wrap at level J itself}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{coarse_level}
///     \cgalParamDescription{the wrap start's level (not the sphere's, which starts at level 0)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`wrap_start_level(J)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{step_tolerance}
///     \cgalParamDescription{the mean step, relative to the diagonal, that ends level J; a level j
///       between the start and J ends at this × 2^(J − j)}
///     \cgalParamType{`double`, in (0, 1)}
///     \cgalParamDefault{2e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{bytes the whole fit may take, checked before any wrap is computed}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{0: the memory the machine has available now}
///   \cgalParamNEnd
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{CGAL's: the point of each element of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the dome, its start, the wrap start and, for the sphere, why
/// \throws what `fit_geodesic_dome` throws (Invalid_input on a bad cloud or bad
///   parameters, also for `Deformable_model`; Memory_limit_exceeded before any
///   wrap is computed; Cancelled)
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = parameters::Default_named_parameters>
auto fit_geodesic_dome_from_wrap(const PointRange& points, const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using PointMap = typename CGAL::GetPointMap<PointRange, NamedParameters>::const_type;
  using Point = typename boost::property_traits<PointMap>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  static_assert(parameters::is_default_parameter<NamedParameters, internal_np::initial_nodes_t>::value,
                "fit_geodesic_dome_from_wrap computes the initial nodes: do not pass initial_nodes");
  const PointMap pmap = choose_parameter<PointMap>(get_parameter(np, CGAL::internal_np::point_map));
  if (choose_parameter(get_parameter(np, internal_np::fitting_method), Fitting_method::Surface_attraction) !=
      Fitting_method::Surface_attraction)
    throw Invalid_input("fit_geodesic_dome_from_wrap: the wrap start needs the surface attraction method");

  // the level the fit will choose, from the distinct points, so that the start's
  // level follows it; the memory is checked before any wrap
  const std::vector<internal::Fit_point> validated = internal::validated_points(points, pmap);
  std::size_t distinct = 0;
  for (char r : internal::Cloud_searcher::repeats(validated)) distinct += !r;
  const double ppn = choose_parameter(get_parameter(np, internal_np::points_per_node), 0.0);
  if (!parameters::is_default_parameter<NamedParameters, internal_np::points_per_node_t>::value && !(ppn > 0))
    throw Invalid_input("fit_geodesic_dome_from_wrap: points_per_node must be positive");
  const int J = choose_parameter(get_parameter(np, internal_np::level),
                                 automatic_fit_level(distinct, Fitting_method::Surface_attraction, ppn));
  if (J < 0 || J > maximum_supported_level)
    throw Invalid_input("fit_geodesic_dome_from_wrap: level " + std::to_string(J) + " not in [0, " +
                        std::to_string(maximum_supported_level) + "]");
  internal::check_memory(fit_memory_needed(J, distinct),
                         choose_parameter(get_parameter(np, internal_np::memory_limit), std::uint64_t(0)),
                         "fitting level " + std::to_string(J) + " (" + std::to_string(number_of_facets(J)) +
                             " nodes) to " + std::to_string(distinct) + " points");
  const int j0 = !choose_parameter(get_parameter(np, internal_np::coarse_to_fine), true)
                     ? J
                     : std::max(0, std::min(J, choose_parameter(get_parameter(np, internal_np::coarse_level),
                                                                wrap_start_level(J))));

  Wrap_fit<K> out;
  // the outlier test of the wrap start, which the fit reuses when the validated
  // points are the distinct ones it tests (no repeats)
  std::vector<std::size_t> inliers;
  const auto at_level = Named_parameters<int, internal_np::level_t, NamedParameters>(J, np);
  // the sphere's start is coarse to fine from level 0, whatever the wrap's level
  const auto from_sphere = [&] { return fit_geodesic_dome<ConcurrencyTag>(points, at_level.coarse_level(0)); };
  const auto faces_left = [](const Fitted_dome<K>& d) {
    return d.history.empty() ? 0L : std::max(0L, d.history.back().crossing_faces);
  };
  try {
    out.wrap = internal::wrap_start_of_validated<internal::is_parallel<ConcurrencyTag>(), K>(
        validated, j0, internal::default_descent_sweeps, &inliers);
  } catch (const Invalid_input& e) {
    out.start = Fit_start::Sphere;
    out.sphere_reason = e.what();
    const std::string prefix = "compute_wrap_start: ";
    if (out.sphere_reason.compare(0, prefix.size(), prefix) == 0) out.sphere_reason.erase(0, prefix.size());
    out.dome = from_sphere();
    return out;
  }
  // The start untangled as the fit untangles a level's start. One that stays
  // tangled is not fitted: the fit retries as it moves, but it keeps what it
  // cannot undo, and such starts (shells around the fists of CGAL's hand, before
  // the ladder refused them) ended with crossings. The untangled start is the fit's (its untangling then has
  // nothing to do, and the dome is the same as from the start itself).
  std::vector<typename K::Point_3> start;
  {
    constexpr bool parallel = internal::is_parallel<ConcurrencyTag>();
    const Icosahedral_hierarchy h(j0);
    std::vector<std::unique_ptr<internal::Level_surface_check>> checks;
    for (int j = 0; j <= j0; ++j) checks.emplace_back(new internal::Level_surface_check(h, j, parallel));
    std::vector<internal::Fit_point> P;
    for (const auto& p : out.wrap.nodes) P.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    const std::size_t tangled =
        internal::untangle_level_start(h, j0, checks, P, internal::Fit_settings().untangle_rounds).first;
    if (tangled > 0) {
      out.start = Fit_start::Sphere;
      out.sphere_reason = "the wrap start at level " + std::to_string(j0) + " crosses itself (" +
                          std::to_string(tangled) + " faces) and smoothing does not untangle it";
      out.dome = from_sphere();
      return out;
    }
    for (const auto& p : P) start.emplace_back(p[0], p[1], p[2]);
  }
  internal::Fit_from_start from;
  from.distinct_inliers = distinct == validated.size() ? &inliers : nullptr;
  from.refines_start = true;
  out.dome = internal::fit_geodesic_dome_impl<ConcurrencyTag>(points, at_level.coarse_level(j0).initial_nodes(start), from);
  const long left = faces_left(out.dome);
  if (left > 0 || out.wrap.gap_points > 0) {
    // A start from the points and the gaps of their sampling is a guess where the
    // sampling is sparse: parts closer than its spacing may be joined there. The
    // fit from the sphere then runs too, and the one nearer to the points both
    // ways (`internal::two_sided_p99`) is kept, fewer crossing faces first.
    Fitted_dome<K> sphere = from_sphere();
    const long sphere_left = faces_left(sphere);
    bool take = sphere_left < left;
    double w = 0, s = 0;
    if (!take && sphere_left == left && out.wrap.gap_points > 0) {
      w = internal::two_sided_p99(out.dome.nodes, J, validated, inliers);
      s = internal::two_sided_p99(sphere.nodes, J, validated, inliers);
      take = s < w;
    }
    if (take) {
      out.dome = std::move(sphere);
      out.start = Fit_start::Sphere;
      char why[200];
      if (sphere_left < left)
        std::snprintf(why, sizeof why, "the fit from the wrap start left %ld crossing faces", left);
      else // relative_alpha / alpha: one over the diagonal the wrap's ladder is relative to
        std::snprintf(why, sizeof why,
                      "the fit from the wrap start (the gaps of the sampling filled) is farther from the points: "
                      "%.3g against %.3g of the diagonal",
                      w * out.wrap.relative_alpha / out.wrap.alpha, s * out.wrap.relative_alpha / out.wrap.alpha);
      out.sphere_reason = why;
    }
  }
  return out;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif

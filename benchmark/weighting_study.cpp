// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
//
// weighting_study: when does the weighting of the bio-Haar transform matter?
// Five weightings analyse the same fitted dome of each shape: uniform (eq. 13),
// planar (flat icosahedral areas), spherical (doubles), exact (MPFR, rounded once)
// and a data-driven one, the fitted surface's own facet areas at the finest level
// (`Face_area_map`). Every metric is geometric and the same for every weighting:
// distances from the truth to a surface (AABB tree), enclosed volume, centroid.
// doc/weighting_study.md is the chapter; scripts/weighting_study.sh runs this
// program, gnuplot and the chapter's table update.
//
//   weighting_study [--data DIR] [--out DIR] [--quick]
//     --data   CGAL's data set (the directory holding meshes/); default: the build's data/data
//     --out    where tables.md, the .dat files and plots.gp go (default: weighting_study)
//     --quick  the ellipsoid, the superquadric and the bull; areas to level 8, deep facets
//              to level 14, cost at level 6 (a test that the study runs)
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/denoise.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/label_shape.h>
#include <CGAL/Spherical_wavelet/selective_fusion.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/weighting.h>
#include <CGAL/Spherical_wavelet/wrap_start.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/property_map.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = SW::parameters;
namespace SYN = SW::synthetic;
namespace fs = std::filesystem;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Coefficients = SW::Multiresolution_coefficients<Point>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>>>;

#ifndef SW_STUDY_DEFAULT_DATA
#define SW_STUDY_DEFAULT_DATA "data"
#endif

namespace {

std::string format(const char* f, ...) {
  char buf[512];
  va_list a;
  va_start(a, f);
  std::vsnprintf(buf, sizeof buf, f, a);
  va_end(a);
  return buf;
}

double norm(const Point& p) { return std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// A shape: its clouds (clean, with 0.5 % noise) and dense samples of its true surface.
struct Shape {
  std::string name;
  std::vector<Point> clean, noisy, truth;
  double diag = 1; // of the truth's box (the real meshes') or its samples' (the synthetic shapes'): the unit of every distance
};

constexpr std::size_t truth_samples = 30000;

template <class S>
Shape synthetic(const std::string& name, const S& s, std::size_t n) {
  Shape r;
  r.name = name;
  auto c = s.sample(n, 1);
  r.clean = c.points;
  SYN::add_gaussian_noise(c, 0.005, 2);
  r.noisy = c.points;
  r.truth = s.sample(truth_samples, 3).points;
  r.diag = SYN::internal::bounding_box_diagonal(r.truth);
  return r;
}

/// A mesh of CGAL's data set: its vertices as the clean cloud (a scan's points),
/// uniform samples of its triangles as the truth. Empty name when it is missing.
Shape real(const std::string& dir, const std::string& name) {
  Shape r;
  std::ifstream in(dir + "/meshes/" + name + ".off");
  std::string tok;
  std::size_t nv = 0, nf = 0, ne = 0;
  if (!(in >> tok >> nv >> nf >> ne) || tok != "OFF") return r;
  std::vector<Point> v(nv);
  for (auto& p : v) {
    double x, y, z;
    in >> x >> y >> z;
    p = Point(x, y, z);
  }
  std::vector<Triangle> tris;
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t k, a, b, c;
    in >> k >> a >> b >> c;
    if (!in || k != 3 || a >= nv || b >= nv || c >= nv) return r;
    tris.emplace_back(v[a], v[b], v[c]);
  }
  std::vector<double> cum(tris.size());
  double total = 0;
  for (std::size_t f = 0; f < tris.size(); ++f) cum[f] = total += std::sqrt(tris[f].squared_area());
  SYN::Random rng(3);
  for (std::size_t i = 0; i < truth_samples; ++i) {
    const std::size_t f = std::size_t(std::lower_bound(cum.begin(), cum.end(), rng.uniform() * total) - cum.begin());
    double u = rng.uniform(), w = rng.uniform();
    if (u + w > 1) u = 1 - u, w = 1 - w;
    const Triangle& t = tris[std::min(f, tris.size() - 1)];
    r.truth.push_back(t[0] + u * (t[1] - t[0]) + w * (t[2] - t[0]));
  }
  r.name = name;
  r.clean = v;
  SW::Point_cloud<K> c;
  c.points = v;
  SYN::add_gaussian_noise(c, 0.005, 2);
  r.noisy = c.points;
  r.diag = SYN::internal::bounding_box_diagonal(v);
  return r;
}

/// The closed triangle surface of level j from λ_j (DESIGN §5).
std::vector<Triangle> level_triangles(const SW::Icosahedral_hierarchy& h, int j, const std::vector<Point>& lambda) {
  const auto v = SW::surface_vertices_from_facet_values(h, j, lambda);
  std::vector<Triangle> t;
  t.reserve(h.facets(j).size());
  const auto P = [&](std::uint32_t i) { return Point(v[i][0], v[i][1], v[i][2]); };
  for (const auto& f : h.facets(j)) t.emplace_back(P(f[0]), P(f[1]), P(f[2]));
  return t;
}

struct Errors {
  double mean = 0, p99 = 0; // % of the truth's diagonal
};

/// Truth → surface distances (AABB tree), in % of the diagonal.
Errors truth_to_surface(const std::vector<Triangle>& tris, const Shape& s) {
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  std::vector<double> d(s.truth.size());
  tbb::parallel_for(std::size_t(0), d.size(), [&](std::size_t i) { d[i] = std::sqrt(tree.squared_distance(s.truth[i])); });
  Errors e;
  e.mean = 100 * std::accumulate(d.begin(), d.end(), 0.0) / double(d.size()) / s.diag;
  const auto k = d.begin() + std::ptrdiff_t(0.99 * double(d.size() - 1));
  std::nth_element(d.begin(), k, d.end());
  e.p99 = 100 * *k / s.diag;
  return e;
}

/// Enclosed volume and its centroid (signed tetrahedra from the first vertex: any
/// origin serves a closed surface, a near one rounds less).
struct Solid {
  double volume = 0;
  std::array<double, 3> centroid{};
};

Solid solid(const std::vector<Triangle>& tris) {
  const Point o = tris.front()[0];
  Solid s;
  for (const auto& t : tris) {
    const auto a = t[0] - o, b = t[1] - o, c = t[2] - o;
    const double v = CGAL::scalar_product(a, CGAL::cross_product(b, c)) / 6;
    s.volume += v;
    const auto m = (a + b + c) / 4;
    s.centroid[0] += v * m.x(), s.centroid[1] += v * m.y(), s.centroid[2] += v * m.z();
  }
  for (int i = 0; i < 3; ++i) s.centroid[i] = s.centroid[i] / s.volume + (i == 0 ? o.x() : i == 1 ? o.y() : o.z());
  return s;
}

/// One weighting: its name, the child weights of levels 1..J and its measure α
/// of every level (the one whose α-weighted mean of λ_j it keeps).
struct Weighting {
  std::string name;
  std::shared_ptr<const SW::Transform_weights> w;
  std::vector<std::vector<double>> alpha;
};

template <class Policy>
Weighting make_weighting(const SW::Icosahedral_hierarchy& h, int J, const Policy& p, const std::string& name) {
  Weighting r{name, std::make_shared<const SW::Transform_weights>(SW::make_transform_weights(h, p, J)), {}};
  for (int j = 0; j <= J; ++j) r.alpha.push_back(p.facet_areas(h, j));
  return r;
}

const char* const built_in[] = {"uniform", "planar", "spherical", "exact"};

/// The four built-in weightings and the data-driven one: the areas of the
/// level-J surface of `nodes`, summed upwards by `Face_area_map`.
std::vector<Weighting> weightings(const SW::Icosahedral_hierarchy& h, int J, const std::vector<Point>& nodes) {
  std::vector<Weighting> r;
  r.push_back(make_weighting(h, J, SW::Uniform(), "uniform"));
  r.push_back(make_weighting(h, J, SW::Planar_area(), "planar"));
  r.push_back(make_weighting(h, J, SW::Spherical_area(), "spherical"));
  r.push_back(make_weighting(h, J, SW::Exact_spherical_area(), "exact"));
  const auto tris = level_triangles(h, J, nodes);
  std::vector<double> areas(tris.size());
  double mean = 0;
  for (std::size_t k = 0; k < tris.size(); ++k) mean += areas[k] = std::sqrt(tris[k].squared_area());
  mean /= double(areas.size());
  for (auto& a : areas) a = std::max(a, 1e-9 * mean); // a degenerate facet keeps a positive weight
  const auto map = boost::make_iterator_property_map(areas.begin(), boost::typed_identity_property_map<std::size_t>());
  r.push_back(make_weighting(h, J, SW::make_face_area_map(map, J), "data"));
  return r;
}

/// A model holding the coefficients and weights of any weighting (a data-driven
/// one included: such a model lives in memory, write_model refuses it).
SW::Multiresolution_model<K> model_of(const Coefficients& c, const Weighting& w, const SW::Fitted_dome<K>& dome) {
  SW::Multiresolution_model<K> m(w.w);
  m.geometry = c;
  m.center = {dome.center.x(), dome.center.y(), dome.center.z()};
  m.radius = dome.radius;
  m.bbox = dome.bbox;
  m.input_points = dome.input_points;
  return m;
}

/// Out of the study's tables: one Markdown table.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string str() const {
    std::string s = "|";
    for (const auto& h : header) s += " " + h + " |";
    s += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) s += i ? "---:|" : "---|";
    s += "\n";
    for (const auto& r : rows) {
      s += "|";
      for (const auto& c : r) s += " " + c + " |";
      s += "\n";
    }
    return s;
  }
};

std::string sci(double x) { return x == 0 ? "0" : format("%.1e", x); }

using Clock = std::chrono::steady_clock;

/// The fastest of `reps` runs of each of `f`, in ms, run in turn (f0, f1, …, f0, f1, …)
/// so that a busy moment of a shared machine slows them alike.
std::vector<double> fastest_ms(int reps, const std::vector<std::function<void()>>& f) {
  std::vector<double> t(f.size(), std::numeric_limits<double>::infinity());
  for (int r = 0; r < reps; ++r)
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto t0 = Clock::now();
      f[i]();
      t[i] = std::min(t[i], std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  return t;
}

} // namespace

int main(int argc, char** argv) try {
  std::string data = SW_STUDY_DEFAULT_DATA "/data", out = "weighting_study";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--quick") quick = true;
    else {
      std::fprintf(stderr, "weighting_study: unknown argument '%s' (expected --data DIR, --out DIR, --quick)\n", a.c_str());
      return 2;
    }
  }
  fs::create_directories(out);
  const auto t_start = Clock::now();
  auto progress = [&](const std::string& what) {
    std::fprintf(stderr, "[%6.1f s] %s\n", std::chrono::duration<double>(Clock::now() - t_start).count(), what.c_str());
  };

  // ---- the shapes: synthetic truths, then CGAL's genus-0 meshes
  std::vector<Shape> shapes;
  shapes.push_back(synthetic("ellipsoid", SYN::Ellipsoid<K>(1.0, 0.7, 0.5), 20000));
  shapes.push_back(synthetic("superquadric", SYN::Superquadric<K>(1.0, 0.8, 0.6, 0.3, 0.3), 20000));
  if (!quick) {
    shapes.push_back(synthetic("amphora", SYN::Surface_of_revolution<K>::amphora(), 20000));
    shapes.push_back(synthetic("L capsules", SYN::Capsule_union<K>::l_shape(), 20000));
  }
  std::vector<std::string> missing;
  for (const char* n : quick ? std::vector<const char*>{"bull"} : std::vector<const char*>{"bull", "camel", "armadillo", "bunny00"}) {
    Shape s = real(data, n);
    if (s.name.empty()) missing.push_back(n);
    else shapes.push_back(std::move(s));
  }
  if (!missing.empty())
    std::fprintf(stderr, "weighting_study: CGAL's data set not found in %s (scripts/install_deps.sh --demo); "
                         "skipping %zu real shapes\n", data.c_str(), missing.size());

  std::string md; // the tables of the chapter
  std::ofstream lin(out + "/linear.dat"), nonlin(out + "/nonlinear.dat"), areas_dat(out + "/areas.dat");
  lin << "# shape-index level weighting-index mean% p99% mean-excess-over-exact%\n";
  nonlin << "# shape-index kept-details weighting-index mean% mean-excess-over-exact%\n";

  Table t_lin{{"shape", "J", "level", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_lin_sum{{"shape", "J", "points", "start", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_nonlin{{"shape", "kept details", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_vol{{"shape", "level", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_mean{{"shape", "measure of the mean", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_den{{"shape", "noisy dome's error; rule", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_fus{{"shape", "faces (target)", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_lab{{"shape", "levels", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_agree{{"shape", "levels", "uniform", "planar", "spherical", "exact", "data"}, {}};
  Table t_num{{"shape", "level", "λ or γ: median", "max", "max / diagonal"}, {}};

  int max_J = 0;
  // the command-line tool's fit: from the cloud's alpha wrap (or the sphere when the
  // wrap cannot serve), surface attraction, automatic level
  std::vector<SW::Fitted_dome<K>> domes, noisy_domes;
  std::vector<std::string> starts;
  for (const auto& s : shapes) {
    progress("fitting " + s.name + " (clean and noisy)");
    auto fit = SW::fit_geodesic_dome_from_wrap(s.clean);
    starts.push_back(fit.start == SW::Fit_start::Wrap ? "wrap" : "sphere");
    domes.push_back(std::move(fit.dome));
    // one level finer than the automatic one, so that the dome keeps more of the
    // noise for the filter to remove (fewer points per node average less of it)
    noisy_domes.push_back(SW::fit_geodesic_dome_from_wrap(s.noisy, SWP::level(domes.back().level + 1)).dome);
    max_J = std::max(max_J, domes.back().level + 1);
  }
  const SW::Icosahedral_hierarchy h(max_J);

  for (std::size_t si = 0; si < shapes.size(); ++si) {
    const Shape& s = shapes[si];
    const auto& dome = domes[si];
    const int J = dome.level;
    progress("metrics of " + s.name + format(" (level %d)", J));
    const auto W = weightings(h, J, dome.nodes);
    std::vector<Coefficients> C;
    for (const auto& w : W) C.push_back(SW::analyze(dome.nodes, *w.w));

    // 1. linear approximation: the level-j surface against the truth
    std::vector<std::vector<Errors>> E(W.size(), std::vector<Errors>(std::size_t(J) + 1));
    std::vector<std::vector<std::vector<Point>>> L(W.size());
    for (std::size_t wi = 0; wi < W.size(); ++wi)
      for (int j = 0; j <= J; ++j) {
        L[wi].push_back(SW::synthesize(C[wi], j, *W[wi].w));
        E[wi][std::size_t(j)] = truth_to_surface(level_triangles(h, j, L[wi].back()), s);
      }
    for (std::size_t wi = 0; wi < W.size(); ++wi)
      for (int j = 0; j <= J; ++j)
        lin << si << " " << j << " " << wi << " " << E[wi][std::size_t(j)].mean << " " << E[wi][std::size_t(j)].p99 << " "
            << 100 * (E[wi][std::size_t(j)].mean / E[3][std::size_t(j)].mean - 1) << "\n";
    lin << "\n\n";
    for (int j = 0; j <= J; ++j) {
      std::vector<std::string> row{s.name, std::to_string(J), std::to_string(j)};
      for (std::size_t wi = 0; wi < W.size(); ++wi)
        row.push_back(format("%.3f / %.2f", E[wi][std::size_t(j)].mean, E[wi][std::size_t(j)].p99));
      t_lin.rows.push_back(row);
    }
    // the largest excess over exact of the mean error, over levels 0..J-1 and over N < all
    auto worst_excess = [](const std::vector<double>& e, const std::vector<double>& ref) {
      double worst = 0;
      for (std::size_t i = 0; i < e.size(); ++i) {
        const double x = e[i] / ref[i] - 1;
        if (std::abs(x) > std::abs(worst)) worst = x;
      }
      return worst;
    };
    std::vector<std::vector<double>> lin_mean(W.size());
    for (std::size_t wi = 0; wi < W.size(); ++wi)
      for (int j = 0; j < J; ++j) lin_mean[wi].push_back(E[wi][std::size_t(j)].mean);

    // 2. nonlinear approximation: the N largest details (Euclidean norm of the 3-D detail)
    {
      std::size_t total = 0;
      for (int j = 0; j < J; ++j) total += 3 * SW::number_of_facets(j);
      std::vector<std::size_t> grid;
      for (std::size_t n = 32; n < total; n *= 2) grid.push_back(n);
      grid.push_back(total);
      std::vector<std::vector<double>> curve(W.size());
      for (std::size_t wi = 0; wi < W.size(); ++wi) {
        std::vector<std::pair<double, std::size_t>> mag; // (|γ|, index among the details)
        Point* d0 = C[wi].details_begin(0);
        for (std::size_t i = 0; i < total; ++i) mag.emplace_back(norm(d0[i]), i);
        std::stable_sort(mag.begin(), mag.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        for (std::size_t n : grid) {
          Coefficients c = C[wi];
          Point* d = c.details_begin(0);
          for (std::size_t r = n; r < total; ++r) d[mag[r].second] = Point(0, 0, 0);
          const double e = truth_to_surface(level_triangles(h, J, SW::synthesize(c, *W[wi].w)), s).mean;
          curve[wi].push_back(e);
        }
      }
      for (std::size_t wi = 0; wi < W.size(); ++wi)
        for (std::size_t g = 0; g < grid.size(); ++g)
          nonlin << si << " " << grid[g] << " " << wi << " " << curve[wi][g] << " "
                 << 100 * (curve[wi][g] / curve[3][g] - 1) << "\n";
      nonlin << "\n\n";
      for (std::size_t g = 0; g < grid.size(); g += 2) {
        std::vector<std::string> row{s.name, std::to_string(grid[g])};
        for (std::size_t wi = 0; wi < W.size(); ++wi) row.push_back(format("%.3f", curve[wi][g]));
        t_nonlin.rows.push_back(row);
      }
      std::vector<std::string> row{s.name, std::to_string(J), std::to_string(s.clean.size()), starts[si]};
      for (std::size_t wi = 0; wi < W.size(); ++wi) {
        auto c = curve[wi], ref = curve[3];
        c.pop_back(), ref.pop_back(); // every detail kept: the dome itself
        double mean_excess = 0;
        for (std::size_t g = 0; g < c.size(); ++g) mean_excess += c[g] / ref[g] - 1;
        mean_excess /= double(c.size());
        row.push_back(format("%+.2f %% / %+.2f %% (%+.2f %%)", 100 * worst_excess(lin_mean[wi], lin_mean[3]),
                             100 * worst_excess(c, ref), 100 * mean_excess));
      }
      t_lin_sum.rows.push_back(row);
    }

    // 3. what the weighting preserves: volume and centroid of each level's surface
    //    against the finest; the α-weighted mean of the nodes of each level, with
    //    exact areas and with the weighting's own measure
    {
      std::vector<Solid> fine;
      for (std::size_t wi = 0; wi < W.size(); ++wi) fine.push_back(solid(level_triangles(h, J, L[wi][std::size_t(J)])));
      for (int j = 0; j < J; ++j) {
        std::vector<std::string> row{s.name, std::to_string(j)};
        for (std::size_t wi = 0; wi < W.size(); ++wi) {
          const Solid sj = solid(level_triangles(h, j, L[wi][std::size_t(j)]));
          row.push_back(format("%+.2f %% / %.3f %%", 100 * (sj.volume / fine[wi].volume - 1),
                               100 * SW::internal::distance(sj.centroid, fine[wi].centroid) / s.diag));
        }
        t_vol.rows.push_back(row);
      }
      auto drift = [&](const std::vector<std::vector<double>>& alpha, const std::vector<std::vector<Point>>& lambda) {
        auto mean = [&](int j) {
          std::array<double, 3> m{};
          double sa = 0;
          for (std::size_t k = 0; k < alpha[std::size_t(j)].size(); ++k) {
            const double a = alpha[std::size_t(j)][k];
            const Point& p = lambda[std::size_t(j)][k];
            m[0] += a * p.x(), m[1] += a * p.y(), m[2] += a * p.z(), sa += a;
          }
          for (auto& x : m) x /= sa;
          return m;
        };
        const auto mJ = mean(J);
        double d = 0;
        for (int j = 0; j < J; ++j) d = std::max(d, SW::internal::distance(mean(j), mJ) / s.diag);
        return d;
      };
      std::vector<std::string> re{s.name, "exact areas: max_j drift / diagonal"},
          ro{s.name, "its own α: max_j drift / diagonal"};
      for (std::size_t wi = 0; wi < W.size(); ++wi) {
        re.push_back(sci(drift(W[3].alpha, L[wi])));
        ro.push_back(sci(drift(W[wi].alpha, L[wi])));
      }
      t_mean.rows.push_back(re);
      t_mean.rows.push_back(ro);
    }

    // 4a. denoising: the noisy dome, thresholded by the default rule in each weighting
    {
      const auto& nd = noisy_domes[si];
      const int NJ = nd.level;
      const auto NW = weightings(h, NJ, nd.nodes);
      const double before = truth_to_surface(level_triangles(h, NJ, nd.nodes), s).mean;
      std::vector<std::string> row{s.name, format("level %d: %.4f; default rule", NJ, before)};
      std::vector<std::string> forced{s.name, format("levels %d, %d forced", NJ - 2, NJ - 1)};
      for (const auto& w : NW) {
        Coefficients c = SW::analyze(nd.nodes, *w.w), f = c;
        const auto rep = SW::threshold_details(c, *w.w);
        const double after = truth_to_surface(level_triangles(h, NJ, SW::synthesize(c, *w.w)), s).mean;
        std::string levels;
        for (const auto& lr : rep) levels += (levels.empty() ? "" : ",") + std::to_string(lr.level);
        row.push_back(format("%.4f (%+.1f %%, %s)", after, 100 * (after / before - 1),
                             levels.empty() ? "none" : ("level " + levels).c_str()));
        SW::threshold_details(f, *w.w, SWP::threshold_levels(std::vector<int>{NJ - 2, NJ - 1}));
        const double fa = truth_to_surface(level_triangles(h, NJ, SW::synthesize(f, *w.w)), s).mean;
        forced.push_back(format("%.4f (%+.1f %%)", fa, 100 * (fa / before - 1)));
      }
      t_den.rows.push_back(row);
      t_den.rows.push_back(forced);
    }

    // 4b. selective fusion to a quarter of the finest level's faces
    {
      const std::size_t target = SW::number_of_facets(J) / 4;
      std::vector<std::string> row{s.name, std::to_string(target)};
      for (std::size_t wi = 0; wi < W.size(); ++wi) {
        const auto m = model_of(C[wi], W[wi], dome);
        const auto a = SW::selective_fusion(m, h, SWP::target_faces(target));
        CGAL::Surface_mesh<Point> mesh;
        SW::adaptive_surface(m, h, a, mesh);
        std::vector<Triangle> tris;
        for (auto f : mesh.faces()) {
          std::vector<Point> p;
          for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p.push_back(mesh.point(v));
          tris.emplace_back(p[0], p[1], p[2]);
        }
        const Errors e = truth_to_surface(tris, s);
        row.push_back(format("%.3f / %.2f (%zu)", e.mean, e.p99, tris.size()));
      }
      t_fus.rows.push_back(row);
    }

    // 4c. labels of levels 2..J: the sequence, and how many levels agree with
    //     level J's label and with the exact weighting's label of the same level
    {
      std::vector<std::string> row{s.name, format("2..%d", J)}, agree{s.name, format("2..%d", J - 1)};
      std::vector<std::vector<std::string>> tags(W.size());
      for (std::size_t wi = 0; wi < W.size(); ++wi) {
        std::string labels;
        for (int j = 2; j <= J; ++j) {
          const auto l = SW::label_shape(L[wi][std::size_t(j)]);
          tags[wi].push_back(std::string(SW::to_string(l.label)) + "/" + SW::to_string(l.shape));
          labels += (j > 2 ? " · " : "") + tags[wi].back();
        }
        row.push_back(labels);
      }
      for (std::size_t wi = 0; wi < W.size(); ++wi) {
        int finest = 0, exact = 0;
        for (std::size_t i = 0; i + 1 < tags[wi].size(); ++i)
          finest += tags[wi][i] == tags[wi].back(), exact += tags[wi][i] == tags[3][i];
        agree.push_back(format("%d / %d", finest, exact));
      }
      t_lab.rows.push_back(row);
      t_agree.rows.push_back(agree);
    }

    // 5a. coefficients, exact against spherical (doubles), per level
    {
      const Coefficients &e = C[3], &d = C[2];
      auto compare = [&](const Point* a, const Point* b, std::size_t n, const std::string& what) {
        std::vector<double> rel;
        double mx = 0, ab = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const double diff = norm(Point(a[i].x() - b[i].x(), a[i].y() - b[i].y(), a[i].z() - b[i].z()));
          ab = std::max(ab, diff / s.diag);
          if (norm(a[i]) > 0) rel.push_back(diff / norm(a[i])), mx = std::max(mx, rel.back());
        }
        t_num.rows.push_back({s.name, what, sci(median(rel)), sci(mx), sci(ab)});
      };
      compare(&e.scaling(0), &d.scaling(0), SW::number_of_facets(0), "λ_0");
      for (int j = 0; j < J; ++j)
        compare(e.details_begin(j), d.details_begin(j), 3 * SW::number_of_facets(j), format("γ_%d", j));
    }
  }

  // 5b. facet areas in doubles against exact ones: every facet of the hierarchy's
  //     levels, then random deep facets without their level
  Table t_area{{"level", "facets of root face 0", "spherical (double) / exact − 1: median", "max", "planar / exact − 1: median"}, {}};
  {
    const int HL = quick ? 8 : 10, deep = quick ? 14 : 20;
    progress(format("facet areas of levels 0..%d, deep facets to level %d", HL, deep));
    const SW::Icosahedral_hierarchy hh(HL);
    areas_dat << "# level median-rel max-rel planar-median-rel\n";
    for (int j = 0; j <= deep; ++j) {
      std::vector<double> rel, prel;
      std::size_t n = 0;
      if (j <= HL) {
        const auto e = SW::Exact_spherical_area().facet_areas(hh, j);
        const auto d = SW::Spherical_area().facet_areas(hh, j);
        const auto p = SW::Planar_area().facet_areas(hh, j);
        n = e.size();
        // root face 0's subtree: the exact areas of the other 19 repeat it bitwise (they
        // are its rotations); the doubles' errors shown are those of root face 0
        for (std::size_t k = 0; k < std::min(e.size(), std::size_t(1) << (2 * j)); ++k)
          rel.push_back(std::abs(d[k] / e[k] - 1)), prel.push_back(std::abs(p[k] / e[k] - 1));
      } else {
        SYN::Random rng(std::uint64_t(100 + j));
        const std::size_t per_root = std::size_t(1) << (2 * j);
        const SW::Exact_spherical_area exact;
        for (int i = 0; i < 300; ++i) {
          const std::size_t k = rng.index(per_root); // root facet 0
          const auto& F = hh.facet(0, 0);
          auto a = hh.vertex(F[0]), b = hh.vertex(F[1]), c = hh.vertex(F[2]);
          SW::internal::descend_to_facet(a, b, c, j, k, &SW::Icosahedral_hierarchy::normalized_midpoint);
          const double e = exact.facet_area(hh, j, k);
          rel.push_back(std::abs(SW::internal::spherical_triangle_area(a, b, c) / e - 1));
          prel.push_back(std::abs(SW::internal::triangle_area(a, b, c) / e - 1));
        }
        n = rel.size();
      }
      const double mx = *std::max_element(rel.begin(), rel.end());
      areas_dat << j << " " << median(rel) << " " << mx << " " << median(prel) << "\n";
      t_area.rows.push_back({std::to_string(j), j <= HL ? std::to_string(rel.size()) + " (all)" : std::to_string(n) + " random",
                             sci(median(rel)), sci(mx), sci(median(prel))});
    }
  }

  // 6. cost: the weights' precompute and one analysis, against uniform's analysis
  Table t_cost{{"level", "uniform analysis, ms", "measure", "uniform", "planar", "spherical", "exact", "data"}, {}};
  {
    const int CL = quick ? 6 : 8;
    progress(format("cost at level %d", CL));
    const SW::Icosahedral_hierarchy hc(CL);
    std::vector<Point> nodes(SW::number_of_facets(CL));
    for (std::size_t k = 0; k < nodes.size(); ++k) { // the ellipsoid's point along each facet direction
      const auto d = hc.facet_direction(CL, k);
      const double t = 1 / std::sqrt(d[0] * d[0] + d[1] * d[1] / 0.49 + d[2] * d[2] / 0.25);
      nodes[k] = Point(t * d[0], t * d[1], t * d[2]);
    }
    std::vector<SW::Transform_weights> W;
    std::vector<std::function<void()>> build;
    for (const char* n : built_in) {
      W.push_back(SW::make_transform_weights(hc, n, CL));
      build.push_back([&hc, n, CL] { SW::make_transform_weights(hc, n, CL); });
    }
    const auto tris = level_triangles(hc, CL, nodes);
    std::vector<double> ar(tris.size());
    for (std::size_t k = 0; k < tris.size(); ++k) ar[k] = std::sqrt(tris[k].squared_area());
    const auto map = boost::make_iterator_property_map(ar.begin(), boost::typed_identity_property_map<std::size_t>());
    W.push_back(SW::make_transform_weights(hc, SW::make_face_area_map(map, CL), CL));
    build.push_back([&] { SW::make_transform_weights(hc, SW::make_face_area_map(map, CL), CL); });
    const std::vector<double> pre = fastest_ms(5, build);
    // the analysis into storage reused from call to call: the transform's own cost,
    // without the first touch of a new result's pages
    std::vector<Coefficients> out(W.size());
    std::vector<std::function<void()>> analyse;
    for (std::size_t wi = 0; wi < W.size(); ++wi) {
      out[wi] = SW::analyze(nodes, W[wi]);
      analyse.push_back([&, wi] { SW::analyze_into(nodes, W[wi], out[wi]); });
    }
    const std::vector<double> tr = fastest_ms(15, analyse);
    std::vector<std::string> rp{std::to_string(CL), format("%.2f", tr[0]), "precompute / uniform analysis"},
        rt{std::to_string(CL), format("%.2f", tr[0]), "analysis / uniform analysis"};
    for (std::size_t wi = 0; wi < W.size(); ++wi) {
      rp.push_back(format("%.2f", pre[wi] / tr[0]));
      rt.push_back(format("%.2f", tr[wi] / tr[0]));
    }
    t_cost.rows.push_back(rp);
    t_cost.rows.push_back(rt);
  }

  const std::vector<std::pair<std::string, const Table*>> sections = {
      {"Shapes, their fit's start, and each weighting's mean error against exact's: the largest excess over levels "
       "0..J−1 (linear) / over N < all details (nonlinear), and in brackets the nonlinear excess averaged over N",
       &t_lin_sum},
      {"Linear approximation: mean / p99 distance truth → level-j surface, % of the diagonal", &t_lin},
      {"Nonlinear approximation: mean distance (%) with the N largest details kept", &t_nonlin},
      {"Volume and centroid of level j against level J: V_j / V_J − 1 / |c_j − c_J| (% of the diagonal)", &t_vol},
      {"Drift of the α-weighted mean of λ_j from level J's", &t_mean},
      {"Denoising (0.5 % noise, dome one level finer than the automatic one): mean distance truth → surface "
       "(% of the diagonal) after thresholding", &t_den},
      {"Selective fusion to a quarter of the faces: mean / p99 distance (%) (faces)", &t_fus},
      {"Labels (trend/section) of levels 2..J", &t_lab},
      {"Labels: levels 2..J−1 that agree with level J's label / with the exact weighting's label of the same level",
       &t_agree},
      {"Coefficients, exact − spherical (double): relative to the exact coefficient's norm", &t_num},
      {"Facet areas in doubles against exact ones", &t_area},
      {"Cost, one thread (the fastest of 5 precomputes and of 15 analyses into reused storage, run in turn; "
       "data: the areas given)", &t_cost}};
  for (const auto& [title, table] : sections) md += "### " + title + "\n\n" + table->str() + "\n";
  std::ofstream(out + "/tables.md") << md;

  // the plots' script: gnuplot, PNG through cairo
  std::ofstream gp(out + "/plots.gp");
  gp << "set terminal pngcairo size 1400,900 font ',11'\nset key top right box opaque\nset grid\n"
     << "titles = \"uniform planar spherical exact data\"\n"
     << "set linetype 1 lc rgb '#7b3294' lw 2 pt 1\nset linetype 2 lc rgb '#1b9e77' lw 2 pt 2\n"
     << "set linetype 3 lc rgb '#2c7bb6' lw 2 pt 6\nset linetype 4 lc rgb '#000000' lw 1 dt 2 pt 4\n"
     << "set linetype 5 lc rgb '#d7191c' lw 2 pt 7\n";
  // one panel per shape: the excess over exact (column `col` of `data`) of each weighting
  auto panels = [&](const char* png, const char* title, const char* x_setup, const char* data, int col) {
    gp << "set output '" << png << "'\nset multiplot layout 2," << (shapes.size() + 1) / 2 << " title '" << title
       << "'\n" << x_setup << "\n";
    for (std::size_t si = 0; si < shapes.size(); ++si)
      gp << (si == 0 ? "set key top right box opaque\n" : "unset key\n") << "set title '" << shapes[si].name
         << "'\nplot for [w=0:4] '" << data << "' index " << si << " using 2:($3==w ? $" << col
         << " : 1/0) with linespoints lt w+1 title word(titles, w+1)\n";
    gp << "unset multiplot\n";
  };
  panels("weighting_linear.png",
         "Linear approximation: mean distance truth → level-j surface, excess over the exact weighting (%)",
         "set xlabel 'level j'\nset xtics 1", "linear.dat", 6);
  panels("weighting_nonlinear.png",
         "Nonlinear approximation (N largest details): mean distance, excess over the exact weighting (%)",
         "set logscale x\nset xtics auto\nset xlabel 'details kept'", "nonlinear.dat", 5);
  gp << "set terminal pngcairo size 900,600 font ',11'\nset output 'weighting_areas.png'\nunset logscale\nset key\n"
     << "set logscale y\nset format y '%.0e'\nset xlabel 'level'\nset ylabel 'relative difference to the exact area'\n"
     << "set title 'Facet areas: doubles against exact (MPFR)'\nset key top left\n"
     << "plot 'areas.dat' using 1:2 with linespoints title 'spherical (double), median', "
     << "'' using 1:3 with linespoints title 'spherical (double), max', "
     << "'' using 1:4 with linespoints title 'planar, median'\n";
  progress("done: " + out + "/tables.md, *.dat, plots.gp");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "weighting_study: %s\n", e.what());
  return 1;
}

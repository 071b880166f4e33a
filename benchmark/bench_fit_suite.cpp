// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_fit_suite.cpp
/// \brief `fit_geodesic_dome` against Poisson reconstruction on real genus-0 meshes
/// of CGAL's data set, printed as markdown tables. Not a timing benchmark: one run
/// per row, times (wall clock, shared machine) are indicative only; nothing is asserted.
///
/// Each shape's cloud is its mesh's vertices (no normals), clean and with Gaussian
/// noise σ = 0.5 % of the bounding-box diagonal (fixed seed); with `--variants`, also
/// `outliers`: the clean vertices and 0.2 % more points (at least 8), stray returns
/// drawn uniformly in the bounding box widened by a quarter of its size on each
/// side (fixed seed; CGAL's Poisson is not run on it, as they have no normal);
/// `uneven`: the clean vertices with one in 10 kept beyond the middle of the box's
/// longest axis (the paper's Fig. 7); `holes`: the clean vertices without those
/// within 4 % of the diagonal of 3 vertices drawn at random (regions without
/// samples). Both fixed seeds; CGAL's Poisson gets the kept vertices' normals. Methods:
/// - ours, `Surface_attraction` (default) and `Deformable_model` (the paper's), each
///   at the automatic level and at level 4; the surface is level J of the
///   multiresolution model ("spherical" weights) through `surface_from_facet_values`;
///   time = fit + transform + surface;
/// - ours, `Surface_attraction` started at level min(J, 4) from the cloud's alpha
///   wrap (`fit_geodesic_dome_from_wrap`, wrap_start.h), at both levels; time includes
///   the wrap; "(sphere)" after the level where it started from the sphere instead;
/// - CGAL's Poisson (the steps of `poisson_surface_reconstruction_delaunay`, default
///   parameters, with a soup export: see `run_cgal_poisson`), given the mesh's
///   area-weighted vertex normals (an advantage: true normals even on the noisy cloud);
///   with fixed seeds its rows still change a little with the shapes run before
///   (seen on cow: 1322 vs 1424 faces), as if the mesher broke ties by address;
/// - Open3D screened Poisson (if CMake found Open3D): KNN-30 normals, consistent
///   tangent-plane orientation, the depth in 4..8 whose face count is closest to
///   ours at level 4; time = normals + orientation + Poisson (Poisson on one thread:
///   Open3D's parallel Poisson crashes at random, isl-org/Open3D#6828). Where the
///   automatic level of the surface attraction is not 4, a second row
///   (`open3d_poisson_auto`) with the depth whose face count is closest to ours at
///   that level; each of our rows is compared with the Open3D row whose face count
///   is the closer to its own.
///
/// Errors: 30,000 area-uniform samples on the original mesh, distance to the result
/// (AABB tree), mean and 99th percentile in % of the original bbox diagonal (how well
/// the result covers the object); and back, 30,000 samples on the result, distance to
/// the original mesh (how far the result strays from it: a web spanned between two
/// parts, or a bulge where the data has a hole, which the first distance does not
/// see). SI: self-intersecting face pairs
/// (`PMP::self_intersections`); for ours also the worst over every level 0..J.
/// cc and χ = V − E + F are counted on the result's vertex indices.
///
/// `bench_fit_suite [--data DIR] [--shapes a,b] [--variants clean,noisy,outliers,uneven,holes] [--threads N] [--write-dir DIR]`;
/// DIR holds `meshes/*.off` (or `data/meshes`, or the .off files); default
/// `$SW_DATA_DIR`, else `data/` in the build directory. Exits 0 ("skipped")
/// when the data set is not found.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/wrap_start.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/Poisson_reconstruction_function.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/property_map.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/boost/graph/IO/OFF.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "bench_support.h"
#include "cgal_data.h"
#ifdef SW_WITH_OPEN3D
#include "fit_suite_open3d.h"
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = SW::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;
using K = CGAL::Epick;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

namespace {

#ifndef SW_FIT_SUITE_DEFAULT_DATA
#define SW_FIT_SUITE_DEFAULT_DATA "data"
#endif

/// Closed, one component, χ = 2: checked on this machine's data set (CGAL 5.5.1);
/// every input is checked again when loaded.
const char* const default_shapes[] = {"armadillo", "bear",  "blobby",   "bull", "bunny00", "cactus",  "camel", "cow",
                                      "dino",      "diplodocus", "hand", "homer", "man",    "retinal", "triceratops"};

/// The diagonal of the points' bounding box.
template <class Points>
double bbox_diagonal(const Points& points) {
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Components (through shared vertices) and χ of a triangle list, from its indices
/// alone: the same count for a mesh and for a soup that is not one.
struct Topology {
  std::size_t components = 0;
  long chi = 0;
};

Topology topology(std::size_t nv, const std::vector<std::array<std::size_t, 3>>& tris) {
  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(nv, 0);
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(3 * tris.size());
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 3)];
      used[a] = 1;
      edges.emplace_back(std::min(a, b), std::max(a, b));
      parent[find(a)] = find(b);
    }
  std::sort(edges.begin(), edges.end());
  const std::size_t ne = std::size_t(std::unique(edges.begin(), edges.end()) - edges.begin());
  Topology r;
  long v = 0;
  for (std::size_t i = 0; i < nv; ++i)
    if (used[i]) {
      ++v;
      if (find(i) == i) ++r.components;
    }
  r.chi = v - long(ne) + long(tris.size());
  return r;
}

std::vector<std::array<std::size_t, 3>> triangles_of(const Mesh& m) {
  std::vector<std::array<std::size_t, 3>> tris;
  tris.reserve(m.number_of_faces());
  for (auto f : m.faces()) {
    std::array<std::size_t, 3> t{};
    std::size_t i = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      if (i < 3) t[i++] = std::size_t(v);
    tris.push_back(t);
  }
  return tris;
}

std::size_t self_intersecting_pairs(const Mesh& m) {
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections<CGAL::Parallel_if_available_tag>(m, std::back_inserter(pairs));
  return pairs.size();
}

/// One shape: its mesh, the truth samples and the vertex normals CGAL's Poisson gets.
struct Input {
  std::string name;
  Mesh mesh;
  std::shared_ptr<Tree> tree; // of `mesh` once the Input has its place, for the distances back
  double diag = 0;
  std::size_t input_si = 0;
  Topology topo;
  std::vector<Point> samples;
  std::vector<Vector> normals; // per vertex, outward
};

/// Area-weighted vertex normals (sum of the face cross products), turned outward
/// when the mesh's signed volume is negative.
std::vector<Vector> vertex_normals(const Mesh& m) {
  std::vector<Vector> n(m.num_vertices(), CGAL::NULL_VECTOR);
  double volume6 = 0;
  for (auto f : m.faces()) {
    std::array<Mesh::Vertex_index, 3> v;
    std::size_t i = 0;
    for (auto u : CGAL::vertices_around_face(m.halfedge(f), m)) v[i++] = u;
    const Point &a = m.point(v[0]), &b = m.point(v[1]), &c = m.point(v[2]);
    const Vector cr = CGAL::cross_product(b - a, c - a);
    for (auto u : v) n[std::size_t(u)] = n[std::size_t(u)] + cr;
    volume6 += CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN));
  }
  const double sign = volume6 < 0 ? -1.0 : 1.0;
  for (auto& x : n) {
    const double l = std::sqrt(x.squared_length());
    x = l > 0 ? x * (sign / l) : Vector(0, 0, 1);
  }
  return n;
}

/// Loads and checks a shape; an empty string on success, else why it is skipped.
std::string load(const fs::path& file, Input& in) {
  if (!CGAL::IO::read_OFF(file.string(), in.mesh) || in.mesh.is_empty()) return "cannot read " + file.string();
  if (!CGAL::is_triangle_mesh(in.mesh)) return "not a triangle mesh";
  if (!CGAL::is_closed(in.mesh)) return "not closed";
  in.topo = topology(in.mesh.num_vertices(), triangles_of(in.mesh));
  if (in.topo.components != 1 || in.topo.chi != 2)
    return "not genus 0 (" + std::to_string(in.topo.components) + " components, chi " + std::to_string(in.topo.chi) +
           ")";
  in.diag = bbox_diagonal(in.mesh.points());
  in.input_si = self_intersecting_pairs(in.mesh);
  in.samples = sw_bench::sample_mesh(in.mesh, 30000);
  in.normals = vertex_normals(in.mesh);
  return {};
}

/// One line of the table.
struct Row {
  std::string method, token, param;
  bool ok = false;
  std::string error;
  double seconds = 0;
  std::size_t faces = 0;
  double mean = 0, p99 = 0;           // original → result, % of the diagonal
  double back_mean = 0, back_p99 = 0; // result → original, % of the diagonal
  std::size_t si = 0;
  long si_all = -1; // ours only: worst over levels 0..J
  Topology topo;
  std::size_t border_edges = 0; // > 0: an open surface
};

/// Faces, distances from the truth samples, SI, cc and χ of a result.
void measure(const Input& in, const Mesh& m, Row& r) {
  r.faces = m.number_of_faces();
  r.topo = topology(m.num_vertices(), triangles_of(m));
  r.si = self_intersecting_pairs(m);
  for (auto h : m.halfedges())
    if (m.is_border(h)) ++r.border_edges;
  Tree tree(faces(m).first, faces(m).second, m);
  tree.accelerate_distance_queries();
  std::vector<double> d;
  d.reserve(in.samples.size());
  for (const auto& p : in.samples) d.push_back(std::sqrt(tree.squared_distance(p)));
  r.mean = 100.0 * std::accumulate(d.begin(), d.end(), 0.0) / double(d.size()) / in.diag;
  const std::size_t k = std::size_t(0.99 * double(d.size() - 1));
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(k), d.end());
  r.p99 = 100.0 * d[k] / in.diag;
  d.clear();
  for (const auto& p : sw_bench::sample_mesh(m, 30000)) d.push_back(std::sqrt(in.tree->squared_distance(p)));
  r.back_mean = 100.0 * std::accumulate(d.begin(), d.end(), 0.0) / double(d.size()) / in.diag;
  const std::size_t kb = std::size_t(0.99 * double(d.size() - 1));
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(kb), d.end());
  r.back_p99 = 100.0 * d[kb] / in.diag;
  r.ok = true;
}

void write_result(const std::string& dir, const std::string& stem, const Mesh& m) {
  if (dir.empty()) return;
  const fs::path p = fs::path(dir) / (stem + ".off");
  if (!CGAL::IO::write_OFF(p.string(), m, CGAL::parameters::stream_precision(17)))
    std::fprintf(stderr, "bench_fit_suite: cannot write %s\n", p.string().c_str());
}

/// Ours: fit, multiresolution model, level-J surface; then every level's SI.
/// `nearest_node`: surface attraction with the Lloyd pull (`Data_attraction::Nearest_node`),
/// coarse to fine from level 3 and nodes ended on local planes, for comparison.
/// `wrap`: `fit_geodesic_dome_from_wrap` (wrap_start.h); its time includes the wrap.
Row run_ours(const Input& in, const std::vector<Point>& cloud, SW::Fitting_method method, int level, Mesh& m,
             bool nearest_node = false, bool wrap = false) {
  Row r;
  const bool sa = method == SW::Fitting_method::Surface_attraction;
  r.method = std::string("ours ") +
             (sa ? (nearest_node ? "nearest-node pull" : wrap ? "wrap start" : "surface attraction") : "deformable model") +
             (level < 0 ? "" : " L4");
  r.token = std::string("ours_") + (sa ? (nearest_node ? "nn" : wrap ? "wr" : "sa") : "dm") +
            (level < 0 ? "_auto" : "_l" + std::to_string(level));
  try {
    const auto t0 = Clock::now();
    const auto np = SWP::fitting_method(method).data_attraction(nearest_node ? SW::Data_attraction::Nearest_node
                                                                             : SW::Data_attraction::Nearest_surface_point);
    SW::Fitted_dome<K> dome;
    std::string from;
    if (wrap) {
      auto fit = level < 0 ? SW::fit_geodesic_dome_from_wrap<CGAL::Parallel_if_available_tag>(cloud, np)
                           : SW::fit_geodesic_dome_from_wrap<CGAL::Parallel_if_available_tag>(cloud, np.level(level));
      if (fit.start == SW::Fit_start::Sphere) from = " (sphere)";
      dome = std::move(fit.dome);
    } else
      dome = level < 0 ? SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(cloud, np)
             : nearest_node ? SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(cloud, np.level(level).coarse_level(3))
                            : SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(cloud, np.level(level));
    const auto model = SW::make_multiresolution_model(dome, "spherical");
    const int J = dome.level;
    SW::Icosahedral_hierarchy h(J);
    SW::surface_from_facet_values(h, J, model.level_points(J), m);
    r.seconds = seconds_since(t0);
    r.param = (level < 0 ? "auto " : "") + std::to_string(J) + from;
    measure(in, m, r);
    r.si_all = long(r.si);
    for (int j = 0; j < J; ++j) {
      Mesh mj;
      SW::surface_from_facet_values(h, j, model.level_points(j), mj);
      r.si_all = std::max(r.si_all, long(self_intersecting_pairs(mj)));
    }
  } catch (const std::exception& e) {
    r.ok = false, r.error = e.what();
  }
  return r;
}

/// A triangle soup as a result: cc and χ from its own indices; a Surface_mesh for the
/// distances and SI, through `orient_polygon_soup` (which splits non-manifold
/// vertices, if any: SI then also counts the faces touching there).
void measure_soup(const Input& in, std::vector<Point> pts, const std::vector<std::array<std::size_t, 3>>& tris,
                  Mesh& out, Row& r, std::string& note) {
  const Topology topo = topology(pts.size(), tris);
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(tris.size());
  for (const auto& t : tris) polys.push_back({t[0], t[1], t[2]});
  const std::size_t n = pts.size();
  if (!PMP::orient_polygon_soup(pts, polys))
    note += "; not manifold: " + std::to_string(pts.size() - n) + " vertices split to orient it";
  PMP::polygon_soup_to_polygon_mesh(pts, polys, out);
  measure(in, out, r);
  r.topo = topo;
}

/// CGAL's Poisson, with the mesh's normals: the steps of
/// `poisson_surface_reconstruction_delaunay` (CGAL 5.5.1, default parameters),
/// except its last one: `facets_in_complex_2_to_triangle_mesh` walks past the end of
/// the facet list on some surfaces (segfault on camel here); the complex's facets are
/// exported as a soup instead.
Row run_cgal_poisson(const Input& in, const std::vector<Point>& cloud, const std::vector<Vector>& normals, Mesh& out,
                     std::string& note) {
  Row r;
  r.method = "CGAL Poisson (true normals)";
  r.token = "cgal_poisson";
  r.param = "-";
  using PN = std::pair<Point, Vector>;
  using Function = CGAL::Poisson_reconstruction_function<K>;
  using STr = CGAL::Surface_mesher::Surface_mesh_default_triangulation_3_generator<K>::Type;
  using C2t3 = CGAL::Surface_mesh_complex_2_in_triangulation_3<STr>;
  using Surface = CGAL::Implicit_surface_3<K, Function>;
  std::vector<PN> pn;
  pn.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) pn.emplace_back(cloud[i], normals[i]);
  try {
    const auto t0 = Clock::now();
    const CGAL::First_of_pair_property_map<PN> pm;
    const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(pn, 6, CGAL::parameters::point_map(pm));
    Function function(pn.begin(), pn.end(), pm, CGAL::Second_of_pair_property_map<PN>());
    if (!function.compute_implicit_function()) {
      r.error = "no implicit function";
      return r;
    }
    const double sm_angle = 20.0, sm_radius = 30.0, sm_distance = 0.375; // the function's defaults
    const double radius = std::sqrt(function.bounding_sphere().squared_radius());
    const double sphere_radius = 5.0 * radius, dichotomy_error = sm_distance * spacing / 1000.0;
    const Surface surface(function, K::Sphere_3(function.get_inner_point(), sphere_radius * sphere_radius),
                          dichotomy_error / sphere_radius);
    const CGAL::Surface_mesh_default_criteria_3<STr> criteria(sm_angle, sm_radius * spacing, sm_distance * spacing);
    // The mesher's 20 initial points come from CGAL's default generator, seeded with
    // the time: fixed seeds make the row reproducible. Those points sometimes give
    // an empty complex (camel, seed 0), which the library function does not
    // report (it then crashes in its export): the next seed is tried, up to 3.
    std::unique_ptr<STr> trp;
    std::unique_ptr<C2t3> c2t3p;
    for (unsigned seed = 0; seed < 3 && !(c2t3p && c2t3p->number_of_facets() > 0); ++seed) {
      if (seed > 0) note += "; empty surface with seed " + std::to_string(seed - 1);
      c2t3p.reset(), trp = std::make_unique<STr>(), c2t3p = std::make_unique<C2t3>(*trp);
      CGAL::get_default_random() = CGAL::Random(seed);
      CGAL::make_surface_mesh(*c2t3p, surface, criteria, CGAL::Manifold_with_boundary_tag());
    }
    const STr& tr = *trp;
    const C2t3& c2t3 = *c2t3p;
    std::vector<Point> pts;
    std::vector<std::array<std::size_t, 3>> tris;
    std::map<STr::Vertex_handle, std::size_t> index;
    auto id = [&](STr::Vertex_handle v) {
      const auto [it, fresh] = index.emplace(v, pts.size());
      if (fresh) pts.push_back(v->point());
      return it->second;
    };
    for (auto f = c2t3.facets_begin(); f != c2t3.facets_end(); ++f) {
      std::array<std::size_t, 3> t{};
      for (int j = 0; j < 3; ++j) t[std::size_t(j)] = id(f->first->vertex(tr.vertex_triple_index(f->second, j)));
      tris.push_back(t);
    }
    r.seconds = seconds_since(t0);
    if (tris.empty()) {
      r.error = "empty surface";
      return r;
    }
    measure_soup(in, std::move(pts), tris, out, r, note);
  } catch (const std::exception& e) {
    r.ok = false, r.error = e.what();
  }
  return r;
}

#ifdef SW_WITH_OPEN3D
/// Open3D's screened Poisson (see fit_suite_open3d.h).
Row run_open3d(const Input& in, const std::vector<Point>& cloud, std::size_t target_faces, int threads, Mesh& out,
               std::string& note, bool automatic_level = false) {
  Row r;
  r.method = automatic_level ? "Open3D screened Poisson, auto level's faces" : "Open3D screened Poisson";
  r.token = automatic_level ? "open3d_poisson_auto" : "open3d_poisson";
  std::vector<double> xyz;
  xyz.reserve(3 * cloud.size());
  for (const auto& p : cloud) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  const sw_bench::Open3d_poisson_result o = sw_bench::open3d_poisson(xyz, target_faces, threads);
  std::ostringstream tried;
  for (const auto& [d, f] : o.tried) tried << " " << d << ":" << f;
  note = "depth:faces tried" + tried.str();
  if (!o.ok) {
    r.error = o.error;
    return r;
  }
  r.seconds = o.seconds;
  r.param = "depth " + std::to_string(o.depth);
  std::vector<Point> pts;
  for (std::size_t i = 0; i + 2 < o.xyz.size(); i += 3) pts.emplace_back(o.xyz[i], o.xyz[i + 1], o.xyz[i + 2]);
  std::vector<std::array<std::size_t, 3>> tris;
  std::size_t degenerate = 0;
  for (std::size_t i = 0; i + 2 < o.triangles.size(); i += 3) {
    const std::array<std::size_t, 3> t{std::size_t(o.triangles[i]), std::size_t(o.triangles[i + 1]),
                                       std::size_t(o.triangles[i + 2])};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++degenerate;
    else tris.push_back(t);
  }
  if (degenerate) note += "; " + std::to_string(degenerate) + " degenerate faces dropped";
  measure_soup(in, std::move(pts), tris, out, r, note);
  return r;
}
#endif

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

void print_row(const Input& in, std::size_t points, const char* variant, const Row& r) {
  if (!r.ok) {
    std::printf("| %s | %zu | %s | %s | %s | failed: %s | | | | | | | | | |\n", in.name.c_str(), points, variant,
                r.method.c_str(), r.param.c_str(), r.error.c_str());
  } else {
    std::printf("| %s | %zu | %s | %s | %s | %.2f | %zu | %.3f | %.3f | %.3f | %.3f | %zu | %s | %zu | %ld |\n",
                in.name.c_str(), points, variant, r.method.c_str(), r.param.c_str(), r.seconds, r.faces, r.mean, r.p99,
                r.back_mean, r.back_p99, r.si,
                r.si_all < 0 ? "-" : std::to_string(r.si_all).c_str(), r.topo.components, r.topo.chi);
  }
  std::fflush(stdout);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

/// The folder holding `<shape>.off`: DIR/meshes, DIR/data/meshes or DIR itself.
std::string meshes_dir(const std::string& root, const std::string& probe) {
  for (const char* sub : {"meshes", "data/meshes", ""}) {
    const fs::path d = fs::path(root) / sub;
    std::error_code ec;
    if (fs::is_regular_file(d / (probe + ".off"), ec)) return d.string();
  }
  return {};
}

/// The shape's vertices with Gaussian noise σ = 0.5 % of the diagonal (fixed seed).
std::vector<Point> noisy_cloud(const std::vector<Point>& clean, double diag) {
  std::vector<Point> noisy = clean;
  std::mt19937 rng(20260101);
  std::normal_distribution<double> g(0.0, 0.005 * diag);
  for (auto& p : noisy) {
    const double dx = g(rng), dy = g(rng), dz = g(rng); // in this order (arguments have none)
    p = Point(p.x() + dx, p.y() + dy, p.z() + dz);
  }
  return noisy;
}

/// `holes`: the clean vertices without those within 4 % of the diagonal of 3 vertices
/// drawn at random (fixed seed): regions without samples. Returns the indices of
/// the vertices kept, so that CGAL's Poisson gets their normals (`uneven`:
/// `uneven_subset` of test/cgal_data.h, shared with the tests).
std::vector<std::size_t> holes_subset(const std::vector<Point>& clean, double diag) {
  std::mt19937 rng(20261226);
  std::uniform_int_distribution<std::size_t> pick(0, clean.size() - 1);
  Point centre[3];
  for (auto& c : centre) c = clean[pick(rng)];
  const double r2 = (0.04 * diag) * (0.04 * diag);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < clean.size(); ++i)
    if (std::none_of(std::begin(centre), std::end(centre),
                     [&](const Point& c) { return CGAL::squared_distance(clean[i], c) < r2; }))
      kept.push_back(i);
  return kept;
}

/// `--wrap-oracle`: CGAL's `alpha_wrap_3` of each cloud against the wrap start's
/// (`internal::alpha_wrap_points`, its point queries answered from a grid), at the
/// ladder's first three alphas and the wrap start's offset, timed in turn in the
/// same process (the faster of 3 runs each); "same" when the two wraps have the
/// same vertices and faces in the same order.
template <class Inputs>
void compare_wrap_oracles(const Inputs& inputs, const std::vector<std::string>& variants) {
  std::printf("\n| shape | variant | points | alpha / diagonal | wrap vertices | CGAL s | grid s | grid / CGAL | same |\n"
              "|---|---|---:|---:|---:|---:|---:|---:|---|\n");
  double log_sum = 0;
  int n = 0, same_count = 0;
  for (const auto& in : inputs)
    for (const auto& v : variants) {
      if (v != "clean" && v != "noisy") continue;
      const std::vector<Point> clean(in.mesh.points().begin(), in.mesh.points().end());
      const std::vector<Point> pts = v == "noisy" ? noisy_cloud(clean, in.diag) : clean;
      const double diag = bbox_diagonal(pts);
      for (int step = 0; step < 3; ++step) {
        const double alpha = SW::internal::ladder_alpha(step) * diag;
        Mesh a, g;
        double ta = 1e300, tg = 1e300;
        for (int r = 0; r < 3; ++r) {
          Mesh wa, wg;
          auto t0 = Clock::now();
          CGAL::alpha_wrap_3(pts, alpha, alpha / 15, wa);
          ta = std::min(ta, seconds_since(t0));
          t0 = Clock::now();
          SW::internal::alpha_wrap_points(pts, alpha, alpha / 15, wg);
          tg = std::min(tg, seconds_since(t0));
          a = std::move(wa), g = std::move(wg);
        }
        bool same = a.number_of_vertices() == g.number_of_vertices() && a.number_of_faces() == g.number_of_faces() &&
                    std::equal(a.points().begin(), a.points().end(), g.points().begin());
        auto fg = g.faces().begin();
        for (auto f = a.faces().begin(); same && f != a.faces().end(); ++f, ++fg) {
          auto ha = a.halfedge(*f), hg = g.halfedge(*fg);
          for (int k = 0; k < 3 && same; ++k, ha = a.next(ha), hg = g.next(hg))
            same = std::size_t(a.target(ha)) == std::size_t(g.target(hg));
        }
        std::printf("| %s | %s | %zu | %.4f | %zu | %.3f | %.3f | %.2f | %s |\n", in.name.c_str(), v.c_str(), pts.size(),
                    SW::internal::ladder_alpha(step), std::size_t(a.number_of_vertices()), ta, tg, tg / ta,
                    same ? "yes" : "no");
        std::fflush(stdout);
        log_sum += std::log(tg / ta), ++n, same_count += same;
      }
    }
  if (n > 0)
    std::printf("\nGrid / CGAL time, geometric mean over the %d wraps: %.2f; the same wrap in %d of %d.\n", n,
                std::exp(log_sum / n), same_count, n);
}

void usage() {
  std::printf("usage: bench_fit_suite [--data DIR] [--shapes a,b,c] [--rows t1,t2] [--variants v1,v2] [--threads N]\n"
              "                       [--write-dir DIR] [--wrap-oracle]\n"
              "  --wrap-oracle: only the table of CGAL's alpha wrap against the wrap start's (its grid oracle)\n"
              "  --rows: only the rows of these tokens (ours_sa_auto, ours_sa_l4, ours_dm_auto, ours_dm_l4,\n"
              "          ours_nn_l4, ours_wr_auto, ours_wr_l4, cgal_poisson, open3d_poisson,\n"
              "          open3d_poisson_auto); default all\n"
              "  --variants: clouds among clean, noisy, outliers, uneven and holes; default clean,noisy\n");
}

} // namespace

int main(int argc, char** argv) {
  std::string data, write_dir;
  std::vector<std::string> shapes(std::begin(default_shapes), std::end(default_shapes));
  std::vector<std::string> only; // row tokens; empty: all
  std::vector<std::string> variants{"clean", "noisy"};
  int threads = 0;
  bool wrap_oracle = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_fit_suite: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--data") data = value();
    else if (a == "--shapes") shapes = split(value());
    else if (a == "--rows") only = split(value());
    else if (a == "--variants") variants = split(value());
    else if (a == "--threads") threads = std::atoi(value().c_str());
    else if (a == "--write-dir") write_dir = value();
    else if (a == "--wrap-oracle") wrap_oracle = true;
    else if (a == "-h" || a == "--help") return usage(), 0;
    else {
      std::fprintf(stderr, "bench_fit_suite: unknown argument %s\n", a.c_str());
      usage();
      return 2;
    }
  }
  if (shapes.empty() || variants.empty()) return usage(), 2;
  for (const auto& v : variants)
    if (v != "clean" && v != "noisy" && v != "outliers" && v != "uneven" && v != "holes") {
      std::fprintf(stderr, "bench_fit_suite: unknown variant %s\n", v.c_str());
      usage();
      return 2;
    }
  for (const auto& t : only) {
    static const char* const tokens[] = {"ours_sa_auto", "ours_sa_l4", "ours_dm_auto", "ours_dm_l4", "ours_nn_l4",
                                         "ours_wr_auto", "ours_wr_l4", "cgal_poisson", "open3d_poisson",
                                         "open3d_poisson_auto"};
    if (std::find(std::begin(tokens), std::end(tokens), t) == std::end(tokens)) {
      std::fprintf(stderr, "bench_fit_suite: unknown row token %s\n", t.c_str());
      usage();
      return 2;
    }
  }
  const auto wanted = [&](const std::string& token) {
    return only.empty() || std::find(only.begin(), only.end(), token) != only.end();
  };

  std::vector<std::string> roots;
  if (!data.empty()) roots.push_back(data);
  else {
    if (const char* e = std::getenv("SW_DATA_DIR")) roots.push_back(e);
    roots.push_back(SW_FIT_SUITE_DEFAULT_DATA);
  }
  std::string dir;
  for (const auto& r : roots)
    for (const auto& s : shapes)
      if (dir.empty()) dir = meshes_dir(r, s);
  if (dir.empty()) {
    std::printf("bench_fit_suite: skipped: none of the shapes (%s.off, ...) found under", shapes.front().c_str());
    for (const auto& r : roots) std::printf(" %s{/meshes,/data/meshes,}", r.c_str());
    std::printf(" (CGAL's data set: pass --data DIR or set SW_DATA_DIR)\n");
    return 0;
  }
  if (!write_dir.empty()) fs::create_directories(write_dir);

#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> cap;
  if (threads > 0) cap = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
#endif

  std::printf("Data: %s. Distances: original mesh → result and back (result → original), %% of the original bbox diagonal. Time: wall clock, "
              "one run%s.\n",
              dir.c_str(), threads > 0 ? (", thread cap " + std::to_string(threads)).c_str() : "");
#ifdef SW_WITH_OPEN3D
  std::printf("Open3D: normals and orientation on OpenMP threads, Poisson on one thread (isl-org/Open3D#6828).\n");
#else
  std::printf("Open3D not found at configure time: its rows are skipped.\n");
#endif

  // Inputs first: one table of what each shape is.
  std::vector<Input> inputs;
  std::printf("\n| shape | vertices | faces | input SI pairs | note |\n|---|---:|---:|---:|---|\n");
  for (const auto& name : shapes) {
    Input in;
    in.name = name;
    const std::string why = load(fs::path(dir) / (name + ".off"), in);
    std::printf("| %s | %zu | %zu | %s | %s |\n", name.c_str(), std::size_t(in.mesh.number_of_vertices()),
                std::size_t(in.mesh.number_of_faces()),
                why.empty() ? std::to_string(in.input_si).c_str() : "-", why.empty() ? "" : ("skipped: " + why).c_str());
    if (why.empty()) inputs.push_back(std::move(in));
  }
  if (wrap_oracle) {
    compare_wrap_oracles(inputs, variants);
    return 0;
  }
  for (auto& in : inputs) { // the tree keeps a reference to the mesh: built where it stays
    in.tree = std::make_shared<Tree>(faces(in.mesh).first, faces(in.mesh).second, in.mesh);
    in.tree->accelerate_distance_queries();
  }

  std::printf("\n| shape | points | variant | method | level / depth | time s | faces | mean %% | p99 %% | back mean %% | "
              "back p99 %% | SI | SI (all levels) | cc | χ |\n"
              "|---|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::fflush(stdout);

  struct Summary {
    std::string shape, variant;
    std::map<std::string, Row> rows; // by token
  };
  std::vector<Summary> summaries;
  std::vector<std::string> notes;
  std::vector<std::pair<std::string, double>> shape_seconds;

  for (const auto& in : inputs) {
    const auto shape_t0 = Clock::now();
    const std::vector<Point> clean(in.mesh.points().begin(), in.mesh.points().end());
    const std::vector<Point> noisy = noisy_cloud(clean, in.diag);
    // stray returns: 0.2 % more points, at least 8, uniform in the box widened by
    // a quarter of its size on each side
    std::vector<Point> strays = clean;
    {
      const CGAL::Bbox_3 b = CGAL::bbox_3(clean.begin(), clean.end());
      std::mt19937 rng(20261224);
      std::uniform_real_distribution<double> u(-0.25, 1.25);
      const std::size_t extra = std::max<std::size_t>(8, clean.size() / 500);
      for (std::size_t i = 0; i < extra; ++i) {
        const double fx = u(rng), fy = u(rng), fz = u(rng); // in this order
        strays.emplace_back(b.xmin() + fx * (b.xmax() - b.xmin()), b.ymin() + fy * (b.ymax() - b.ymin()),
                            b.zmin() + fz * (b.zmax() - b.zmin()));
      }
    }
    // uneven density and holes: subsets of the clean vertices, with their normals
    const auto subset = [&](const std::vector<std::size_t>& kept, std::vector<Point>& pts, std::vector<Vector>& nrm) {
      for (std::size_t i : kept) pts.push_back(clean[i]), nrm.push_back(in.normals[i]);
    };
    std::vector<Point> uneven, holes;
    std::vector<Vector> uneven_normals, holes_normals;
    subset(uneven_subset(clean), uneven, uneven_normals);
    subset(holes_subset(clean, in.diag), holes, holes_normals);
    for (const std::string& vs : variants) {
      const char* variant = vs.c_str();
      const std::vector<Point>& cloud = vs == "clean"    ? clean
                                        : vs == "noisy"  ? noisy
                                        : vs == "uneven" ? uneven
                                        : vs == "holes"  ? holes
                                                         : strays;
      const std::vector<Vector>& normals = vs == "uneven" ? uneven_normals : vs == "holes" ? holes_normals : in.normals;
      Summary s{in.name, variant, {}};
      const std::string stem = in.name + "_" + variant + "_";
      auto keep = [&](Row r, const Mesh* m) {
        print_row(in, cloud.size(), variant, r);
        if (m && r.ok) write_result(write_dir, stem + r.token, *m);
        if (r.ok && r.border_edges > 0)
          notes.push_back(in.name + " " + variant + ", " + r.method + ": open surface, " +
                          std::to_string(r.border_edges) + " border edges");
        s.rows[r.token] = std::move(r);
      };
      const auto level_token = [](int level) { return level < 0 ? std::string("_auto") : "_l" + std::to_string(level); };
      for (SW::Fitting_method fm : {SW::Fitting_method::Surface_attraction, SW::Fitting_method::Deformable_model})
        for (int level : {-1, 4}) {
          if (!wanted(std::string(fm == SW::Fitting_method::Surface_attraction ? "ours_sa" : "ours_dm") +
                      level_token(level)))
            continue;
          Mesh m;
          Row r = run_ours(in, cloud, fm, level, m);
          keep(std::move(r), &m);
        }
      if (wanted("ours_nn_l4")) {
        Mesh m;
        keep(run_ours(in, cloud, SW::Fitting_method::Surface_attraction, 4, m, true), &m);
      }
      for (int level : {-1, 4}) {
        if (!wanted("ours_wr" + level_token(level))) continue;
        Mesh m;
        keep(run_ours(in, cloud, SW::Fitting_method::Surface_attraction, level, m, false, true), &m);
      }
      if (wanted("cgal_poisson") && vs != "outliers") { // the mesh's normals: none for the strays
        Mesh m;
        std::string note;
        Row r = run_cgal_poisson(in, cloud, normals, m, note);
        if (!note.empty()) notes.push_back(in.name + " " + variant + ", CGAL Poisson: " + note.substr(2));
        keep(std::move(r), &m);
      }
#ifdef SW_WITH_OPEN3D
      if (wanted("open3d_poisson")) {
        Mesh m;
        std::string note;
        Row r = run_open3d(in, cloud, SW::number_of_facets(4), threads, m, note);
        notes.push_back(in.name + " " + variant + ", Open3D: " + note);
        keep(std::move(r), &m);
      }
      // the automatic level's face budget, when it is not level 4's (the clouds
      // have no repeated points: their size is the distinct count the fit uses)
      const int auto_level = SW::automatic_fit_level(cloud.size(), SW::Fitting_method::Surface_attraction);
      if (auto_level != 4 && wanted("open3d_poisson_auto")) {
        Mesh m;
        std::string note;
        Row r = run_open3d(in, cloud, SW::number_of_facets(auto_level), threads, m, note, true);
        notes.push_back(in.name + " " + variant + ", Open3D at the auto level's faces: " + note);
        keep(std::move(r), &m);
      }
#endif
      summaries.push_back(std::move(s));
    }
    shape_seconds.emplace_back(in.name, seconds_since(shape_t0));
  }

  if (!notes.empty()) {
    std::printf("\n");
    for (const auto& n : notes) std::printf("- %s\n", n.c_str());
  }

  // Summary: ours at level 4 (the face budget Open3D's depth is matched to), default method.
  auto ratio = [](const std::map<std::string, Row>& rows, const std::string& a, const std::string& b,
                  double Row::*field) -> double {
    const auto ia = rows.find(a), ib = rows.find(b);
    if (ia == rows.end() || ib == rows.end() || !ia->second.ok || !ib->second.ok || !(ib->second.*field > 0))
      return std::nan("");
    return ia->second.*field / ib->second.*field;
  };
  auto cell = [](double x) { return std::isnan(x) ? std::string("-") : fmt("%.2f", x); };
  std::printf("\nOurs = surface attraction at level 4; ratios < 1 favour ours.\n\n| shape | variant | mean / Open3D | "
              "mean / CGAL Poisson | p99 / Open3D | back mean / Open3D | back mean / CGAL Poisson | back p99 / Open3D | "
              "time / Open3D | shape run s |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& s : summaries) {
    double run_s = 0;
    for (const auto& [n, t] : shape_seconds)
      if (n == s.shape) run_s = t;
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", s.shape.c_str(), s.variant.c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "open3d_poisson", &Row::mean)).c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "cgal_poisson", &Row::mean)).c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "open3d_poisson", &Row::p99)).c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "open3d_poisson", &Row::back_mean)).c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "cgal_poisson", &Row::back_mean)).c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "open3d_poisson", &Row::back_p99)).c_str(),
                cell(ratio(s.rows, "ours_sa_l4", "open3d_poisson", &Row::seconds)).c_str(),
                s.variant == variants.front() ? fmt("%.1f", run_s).c_str() : "");
  }

  // Geometric means over the suite, for each of our four runs.
  std::printf("\nGeometric mean over the suite (shapes × variants with both rows; Open3D: its row whose face count is "
              "the closer to ours).\n\n| ours | mean / Open3D | mean / "
              "CGAL Poisson | p99 / Open3D | back mean / Open3D | back mean / CGAL Poisson | back p99 / Open3D | time / "
              "Open3D |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  // Open3D's row for one of ours: of the depths run, the one whose face count is
  // the closer to its own
  auto open3d_for = [](const std::map<std::string, Row>& rows, const std::string& tok) {
    const auto ours = rows.find(tok), l4 = rows.find("open3d_poisson"), au = rows.find("open3d_poisson_auto");
    if (ours == rows.end() || au == rows.end() || !au->second.ok) return std::string("open3d_poisson");
    if (l4 == rows.end() || !l4->second.ok) return std::string("open3d_poisson_auto");
    const auto off = [&](const Row& o) { return std::abs(std::log(double(o.faces) / double(ours->second.faces))); };
    return std::string(off(au->second) < off(l4->second) ? "open3d_poisson_auto" : "open3d_poisson");
  };
  for (const char* tok : {"ours_sa_auto", "ours_sa_l4", "ours_wr_auto", "ours_wr_l4", "ours_dm_auto", "ours_dm_l4"}) {
    auto gmean = [&](const std::string& other, double Row::*field) {
      double s = 0;
      int n = 0;
      for (const auto& x : summaries) {
        const double r = ratio(x.rows, tok, other == "open3d_poisson" ? open3d_for(x.rows, tok) : other, field);
        if (r > 0) s += std::log(r), ++n;
      }
      return n ? std::exp(s / n) : std::nan("");
    };
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s |\n", tok, cell(gmean("open3d_poisson", &Row::mean)).c_str(),
                cell(gmean("cgal_poisson", &Row::mean)).c_str(), cell(gmean("open3d_poisson", &Row::p99)).c_str(),
                cell(gmean("open3d_poisson", &Row::back_mean)).c_str(),
                cell(gmean("cgal_poisson", &Row::back_mean)).c_str(),
                cell(gmean("open3d_poisson", &Row::back_p99)).c_str(),
                cell(gmean("open3d_poisson", &Row::seconds)).c_str());
  }
  return 0;
}

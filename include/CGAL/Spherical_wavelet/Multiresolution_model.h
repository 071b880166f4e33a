// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Multiresolution_model.h
/// \ingroup PkgSphericalWaveletModel
/// \brief The multiresolution model of an object: the bio-Haar coefficients of
/// the fitted node positions (and of optional per-node attribute channels such
/// as color or normal), the weighting used, and the bounding information of the
/// input (DESIGN §1: cloud → fitted dome → coefficients → surfaces / filters / labels).
///
/// \code
///   auto dome  = fit_geodesic_dome(points);                        // fit_geodesic_dome.h, Fitted_dome.h
///   auto model = make_multiresolution_model(dome, "spherical");
///   auto lambda3 = model.level_points(3);                           // λ_3: node positions of level 3
///   // many models of level J: the weights built once, shared
///   auto w = std::make_shared<const Transform_weights>(make_transform_weights(h, "spherical", J));
///   auto other = make_multiresolution_model(dome2, w);
/// \endcode
#ifndef CGAL_SPHERICAL_WAVELET_MULTIRESOLUTION_MODEL_H
#define CGAL_SPHERICAL_WAVELET_MULTIRESOLUTION_MODEL_H

#include <CGAL/Spherical_wavelet/Fitted_dome.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Point_cloud.h>
#include <CGAL/Spherical_wavelet/Transform_weights.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletModel
 *  @{ */

/// Per-node attribute values (color in [0,1]³, unit normal, ...).
using Channel_value = std::array<double, 3>;

namespace internal {
/// The weights of the built-in policy `name` to level J, built from a hierarchy of level J.
inline std::shared_ptr<const Transform_weights> model_weights(const std::string& name, int J) {
  if (name == Uniform().name()) return std::make_shared<const Transform_weights>(J);
  Icosahedral_hierarchy h(J);
  return std::make_shared<const Transform_weights>(make_transform_weights(h, name, J));
}
} // namespace internal

/// \brief A multiresolution model: the coefficients, the weighting they were
/// computed with, and the input's bounding information. Copyable (copies share
/// the weights), written and read by `model_io.h`.
///
/// The weighting is the `Transform_weights` of a policy (weighting.h), the
/// model's from `make_multiresolution_model` on. A built-in policy's weights
/// depend only on its name and the level, so a model read from a file (which
/// stores the name) builds them on first use; any other policy's weights (a
/// `Face_area_map`, a policy of one's own) are the model's own, shared, and such
/// a model lives in memory only: `write_model` refuses it.
template <class K = CGAL::Simple_cartesian<double>>
struct Multiresolution_model {
  /// the kernel of the geometry
  using Kernel = K;
  /// the kernel's point type, the geometry's value type
  using Point_3 = typename K::Point_3;

  /// Coefficients of the node positions (coarsest level 0 .. finest level J).
  Multiresolution_coefficients<Point_3> geometry;
  /// Extra channels analysed with the same transform, by name ("color", "normal").
  std::map<std::string, Multiresolution_coefficients<Channel_value>> channels;
  /// Center and radius of the initial enclosing sphere of the fit.
  std::array<double, 3> center{{0, 0, 0}};
  /// radius of the initial enclosing sphere of the fit
  double radius = 1;
  /// Bounding box of the input cloud (xmin, ymin, zmin, xmax, ymax, zmax).
  std::array<double, 6> bbox{{0, 0, 0, 0, 0, 0}};
  /// Number of input points the model was fitted to.
  std::size_t input_points = 0;

  /// An empty model weighted "spherical".
  Multiresolution_model() = default;
  /// An empty model with the weights `w` (any policy; see `set_weights`).
  /// \throws Invalid_input if `w` is null
  explicit Multiresolution_model(std::shared_ptr<const Transform_weights> w) {
    if (!w) throw Invalid_input("Multiresolution_model: no weights");
    weighting_ = w->name();
    weights_ = std::move(w);
  }

  /// J, the level of the fitted dome (the finest coefficients).
  int finest_level() const { return geometry.finest_level(); }
  /// The coarsest level of the coefficients (0 unless analysed to a coarser stop).
  int coarsest_level() const { return geometry.coarsest_level(); }
  /// Length of the input cloud's bounding-box diagonal (the unit of every relative error).
  double bbox_diagonal() const {
    return internal::box_diagonal(bbox);
  }

  /// The weighting's name, its policy's `name()`: "uniform", "planar", "spherical"
  /// or "exact" for the built-in ones (`built_in_weightings()`), "user" for a
  /// `Face_area_map`.
  const std::string& weighting() const { return weighting_; }
  /// Whether the weighting is a built-in one, the only ones a model file holds:
  /// weights computed from a built-in policy type (`Transform_weights::is_built_in`),
  /// or none yet under a built-in name.
  bool has_built_in_weighting() const {
    return weights_ ? weights_->is_built_in() : is_built_in_weighting(weighting_);
  }

  /// \brief Declares the coefficients computed with the built-in weighting `name`
  /// (what `read_model` does with the name a file stores); its weights are built on
  /// first use.
  /// \throws Invalid_input unless `name` is one of `built_in_weightings()`
  void set_weighting(const std::string& name) {
    if (!is_built_in_weighting(name))
      throw Invalid_input("Multiresolution_model::set_weighting: unknown weighting '" + name + "' (expected " +
                          internal::built_in_weighting_list() + ")");
    weighting_ = name;
    weights_.reset();
  }

  /// The child weights of the model's weighting, covering its finest level.
  /// \throws Invalid_input when the model's own weights (a weighting that is not
  ///         built in) cover fewer levels than its coefficients
  const Transform_weights& weights() const {
    if (weights_ && weights_->finest_level() >= finest_level()) return *weights_;
    if (!has_built_in_weighting())
      throw Invalid_input("model weighted '" + weighting_ + "': its weights cover levels to " +
                          std::to_string(weights_ ? weights_->finest_level() : -1) + ", its coefficients to " +
                          std::to_string(finest_level()));
    weights_ = internal::model_weights(weighting_, finest_level()); // a function of (name, J): built once
    return *weights_;
  }

  /// \brief Gives the model precomputed weights of its own weighting, shared, not
  /// copied (building a built-in policy's costs a hierarchy and every facet area
  /// of level J): `make_transform_weights(h, weighting()[, L])`, L ≥ J, any
  /// hierarchy h deep enough.
  /// \throws Invalid_input if `w` is null, has another name or covers fewer levels,
  ///         or comes from a policy of one's own (such a model keeps the weights it
  ///         was made with) or is given to a model of such a policy.
  void set_weights(std::shared_ptr<const Transform_weights> w) {
    if (!w || w->name() != weighting_ || w->finest_level() < finest_level() ||
        w->is_built_in() != has_built_in_weighting() || (!w->is_built_in() && w != weights_))
      throw Invalid_input("Multiresolution_model::set_weights: " +
                          (w ? "weights '" + w->name() + "' to level " + std::to_string(w->finest_level())
                             : std::string("no weights")) +
                          " for a model weighted '" + weighting_ + "' to level " + std::to_string(finest_level()));
    weights_ = std::move(w);
  }

  /// λ_j of the geometry: the F_j node positions of level j.
  std::vector<Point_3> level_points(int level) const { return synthesize(geometry, level, weights()); }
  /// λ_j of a channel.
  std::vector<Channel_value> level_channel(const std::string& name, int level) const {
    auto it = channels.find(name);
    if (it == channels.end()) throw Invalid_input("model has no channel '" + name + "'");
    return synthesize(it->second, level, weights());
  }

private:
  std::string weighting_ = "spherical";
  mutable std::shared_ptr<const Transform_weights> weights_;
};

/// \brief Builds a model from node values at level J (critically sampled), with
/// precomputed child weights shared with the caller: those of a level never change,
/// so one `Transform_weights` serves every model of that level.
/// \param nodes F_J node positions
/// \param weights the weights of any policy covering level J, e.g.
///        `std::make_shared<const Transform_weights>(make_transform_weights(h, "spherical", J))`
///        or those of a `Face_area_map`; their `name()` becomes the model's `weighting()`
/// \param channels optional per-node attributes, each F_J values
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`, for the analysis (`analyze`); the
///         model is the same bitwise
/// \throws Invalid_input on a size that is not 20·4^J, null weights or weights not
///         covering J, or a channel of another size
template <class ConcurrencyTag = CGAL::Sequential_tag, class Point>
Multiresolution_model<typename CGAL::Kernel_traits<Point>::Kernel> make_multiresolution_model(
    const std::vector<Point>& nodes, std::shared_ptr<const Transform_weights> weights,
    const std::map<std::string, std::vector<Channel_value>>& channels = {}) {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const int J = internal::level_of_size(nodes.size(), "make_multiresolution_model");
  if (!weights || weights->finest_level() < J)
    throw Invalid_input("make_multiresolution_model: " +
                        (weights ? "weights '" + weights->name() + "' to level " +
                                       std::to_string(weights->finest_level())
                                 : std::string("no weights")) +
                        " for nodes of level " + std::to_string(J));
  for (const auto& [name, values] : channels)
    if (values.size() != nodes.size())
      throw Invalid_input("make_multiresolution_model: channel '" + name + "' has " + std::to_string(values.size()) +
                          " values for " + std::to_string(nodes.size()) + " nodes");
  Multiresolution_model<K> m(weights);
  m.geometry = analyze<ConcurrencyTag>(nodes, *weights);
  for (const auto& [name, values] : channels) m.channels[name] = analyze<ConcurrencyTag>(values, *weights);
  return m;
}

/// \brief Builds a model from node values at level J (critically sampled).
/// \param nodes F_J node positions
/// \param weighting policy name ("uniform", "planar", "spherical", "exact"); its
///        weights are built in every call (for "planar", "spherical" and "exact" a
///        hierarchy and every facet area of level J, benchmark/README.md §Core; the
///        overload above takes them precomputed)
/// \param channels optional per-node attributes, each F_J values
/// \tparam ConcurrencyTag as above
template <class ConcurrencyTag = CGAL::Sequential_tag, class Point>
Multiresolution_model<typename CGAL::Kernel_traits<Point>::Kernel> make_multiresolution_model(
    const std::vector<Point>& nodes, const std::string& weighting,
    const std::map<std::string, std::vector<Channel_value>>& channels = {}) {
  const int J = internal::level_of_size(nodes.size(), "make_multiresolution_model");
  return make_multiresolution_model<ConcurrencyTag>(nodes, internal::model_weights(weighting, J), channels);
}

/// \brief The model of a fitted dome: analysis of its nodes (and channels), plus the
/// dome's bounding information. `weighting` is a built-in policy's name
/// (`std::string`, whose weights are built in the call) or precomputed weights
/// shared with the caller (`std::shared_ptr<const Transform_weights>`), as in the
/// two overloads above. `ConcurrencyTag` as above; in all three overloads it is
/// the only template argument a caller gives, the kernel being the points' or the
/// dome's: `make_multiresolution_model<CGAL::Parallel_if_available_tag>(dome, "spherical")`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Dome, class Weighting,
          class = std::enable_if_t<std::is_same<Dome, Fitted_dome<typename Dome::Kernel>>::value>>
Multiresolution_model<typename Dome::Kernel> make_multiresolution_model(
    const Dome& dome, const Weighting& weighting, const std::map<std::string, std::vector<Channel_value>>& channels = {}) {
  // `Dome` rather than `Fitted_dome<K>`, so that a call with nodes does not
  // instantiate Fitted_dome of their point type while overloads are compared
  using K = typename Dome::Kernel;
  Multiresolution_model<K> m = make_multiresolution_model<ConcurrencyTag>(dome.nodes, weighting, channels);
  m.center = {CGAL::to_double(dome.center.x()), CGAL::to_double(dome.center.y()), CGAL::to_double(dome.center.z())};
  m.radius = dome.radius;
  m.bbox = dome.bbox;
  m.input_points = dome.input_points;
  return m;
}

/// \brief The attribute channels of a dome fitted to `cloud`, each node taking
/// its nearest input point's value (`node_attributes`): "color" when the cloud
/// has colors, "normal" when it has normals, made unit length first so that the
/// coarse levels average directions, not lengths (a zero normal stays zero).
/// \throws Invalid_input if `cloud` is not the cloud of `dome` (another point count)
template <class K, class CK>
std::map<std::string, std::vector<Channel_value>> node_channels(const Fitted_dome<K>& dome,
                                                                const Point_cloud<CK>& cloud) {
  if (cloud.size() != dome.input_points)
    throw Invalid_input("node_channels: a cloud of " + std::to_string(cloud.size()) + " points for a dome fitted to " +
                        std::to_string(dome.input_points));
  std::map<std::string, std::vector<Channel_value>> channels;
  if (cloud.has_colors()) channels["color"] = node_attributes(dome, cloud.colors);
  if (cloud.has_normals()) {
    std::vector<Channel_value> n;
    n.reserve(cloud.size());
    for (const auto& v : cloud.normals) {
      const double x = CGAL::to_double(v.x()), y = CGAL::to_double(v.y()), z = CGAL::to_double(v.z());
      const double l = std::sqrt(x * x + y * y + z * z);
      n.push_back(l > 0 ? Channel_value{x / l, y / l, z / l} : Channel_value{0, 0, 0});
    }
    channels["normal"] = node_attributes(dome, n);
  }
  return channels;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif

// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Adaptive_surface_input.h
/// \ingroup PkgSphericalWaveletPlacement
/// \brief What a vertex placement (a model of `AdaptiveVertexPlacement`,
/// selective_fusion.h) sees of an adaptive surface: the model, the hierarchy, the
/// active set, the level-J surface's vertices and the crack-free triangles.
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_ADAPTIVE_SURFACE_INPUT_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_ADAPTIVE_SURFACE_INPUT_H

#include <CGAL/Spherical_wavelet/Adaptive_facets.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/triangulate.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletPlacement
 *  @{ */

/// \brief The adaptive surface of `facets` being built, as its vertex placement
/// sees it. The state of the active set and the triangles are computed on first
/// use (a placement that needs neither costs nothing more).
template <class K>
class Adaptive_surface_input {
public:
  /// Hierarchy vertex positions, as `finest_positions()`.
  using Positions = std::vector<std::array<double, 3>>;
  /// Triangles as hierarchy vertex indices, as `triangles()`.
  using Triangles = std::vector<std::array<std::uint32_t, 3>>;

  /// The surface of `facets` (an active set of the model's finest level J; `h`
  /// reaches level J).
  Adaptive_surface_input(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                         const Adaptive_facets& facets)
      : model_(model), h_(h), facets_(facets),
        finest_(surface_vertices_from_facet_values(h, model.finest_level(), model.level_points(model.finest_level()))) {}

  /// The model.
  const Multiresolution_model<K>& model() const { return model_; }
  /// The hierarchy.
  const Icosahedral_hierarchy& hierarchy() const { return h_; }
  /// The active set.
  const Adaptive_facets& facets() const { return facets_; }
  /// J, the model's finest level.
  int finest_level() const { return facets_.finest_level; }
  /// The level-J surface's vertex positions (DESIGN §5), size V_J: where every
  /// vertex starts.
  const Positions& finest_positions() const { return finest_; }
  /// The crack-free triangles (red-green, quad diagonals chosen on the level-J
  /// surface), per active facet in order, outward.
  /// \throws Invalid_input unless the active set is a partition of the sphere
  const Triangles& triangles() const {
    if (!triangles_) triangles_ = internal::fusion::triangulate(state(), facets_, [this](std::uint32_t v) { return finest_[v]; });
    return *triangles_;
  }
  /// Whether edge `e` (from corner e to corner e+1) of active facet `f` carries the
  /// midpoint of a finer neighbor.
  bool is_split(const Active_facet& f, int e) const {
    return f.level < finest_level() && state().split(f.level, f.index, e);
  }
  /// The active set's state (one byte per facet of every level).
  /// \throws Invalid_input unless the active set is a partition of the sphere
  const internal::fusion::Active_state& state() const {
    if (!state_) state_.emplace(h_, facets_);
    return *state_;
  }

private:
  const Multiresolution_model<K>& model_;
  const Icosahedral_hierarchy& h_;
  const Adaptive_facets& facets_;
  Positions finest_;
  mutable std::optional<internal::fusion::Active_state> state_;
  mutable std::optional<Triangles> triangles_;
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif

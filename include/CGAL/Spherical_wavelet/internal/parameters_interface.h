// SPDX-License-Identifier: GPL-3.0-or-later
// The closed list of the package's own named parameters: (tag type, tag value, function name).
// One place, so that every algorithm reads the same names.
// No include guard: included several times with different definitions of the macro.

// core
CGAL_SW_add_named_parameter(memory_limit_t, memory_limit, memory_limit)
// fitting
CGAL_SW_add_named_parameter(level_t, level, level)
CGAL_SW_add_named_parameter(points_per_node_t, points_per_node, points_per_node)
CGAL_SW_add_named_parameter(fitting_method_t, fitting_method, fitting_method)
CGAL_SW_add_named_parameter(matching_t, matching, matching)
CGAL_SW_add_named_parameter(data_attraction_t, data_attraction, data_attraction)
CGAL_SW_add_named_parameter(directional_weight_t, directional_weight, directional_weight)
CGAL_SW_add_named_parameter(approximation_force_t, approximation_force, approximation_force)
CGAL_SW_add_named_parameter(curvature_force_t, curvature_force, curvature_force)
CGAL_SW_add_named_parameter(damping_t, damping, damping)
CGAL_SW_add_named_parameter(normal_smoothing_t, normal_smoothing, normal_smoothing)
CGAL_SW_add_named_parameter(tangential_release_t, tangential_release, tangential_release)
CGAL_SW_add_named_parameter(max_iterations_t, max_iterations, max_iterations)
CGAL_SW_add_named_parameter(maximum_grid_cells_t, maximum_grid_cells, maximum_grid_cells)
CGAL_SW_add_named_parameter(tolerance_t, tolerance, tolerance)
CGAL_SW_add_named_parameter(step_tolerance_t, step_tolerance, step_tolerance)
CGAL_SW_add_named_parameter(coarse_to_fine_t, coarse_to_fine, coarse_to_fine)
CGAL_SW_add_named_parameter(coarse_level_t, coarse_level, coarse_level)
CGAL_SW_add_named_parameter(initial_nodes_t, initial_nodes, initial_nodes)
CGAL_SW_add_named_parameter(visitor_t, visitor, visitor)
CGAL_SW_add_named_parameter(number_of_threads_t, number_of_threads, number_of_threads)
// processing
CGAL_SW_add_named_parameter(zero_levels_t, zero_levels, zero_levels)
CGAL_SW_add_named_parameter(threshold_t, threshold, threshold)
CGAL_SW_add_named_parameter(soft_threshold_t, soft_threshold, soft_threshold)
CGAL_SW_add_named_parameter(target_faces_t, target_faces, target_faces)
CGAL_SW_add_named_parameter(fusion_steps_t, fusion_steps, fusion_steps)
CGAL_SW_add_named_parameter(prefusion_factor_t, prefusion_factor, prefusion_factor)
CGAL_SW_add_named_parameter(bounded_normal_change_t, bounded_normal_change, bounded_normal_change)
CGAL_SW_add_named_parameter(threshold_levels_t, threshold_levels, threshold_levels)
CGAL_SW_add_named_parameter(level_scaling_t, level_scaling, level_scaling)
CGAL_SW_add_named_parameter(geometry_details_t, geometry_details, geometry_details)
CGAL_SW_add_named_parameter(channel_threshold_t, channel_threshold, channel_threshold)
CGAL_SW_add_named_parameter(filter_channels_t, filter_channels, filter_channels)
// labelling
CGAL_SW_add_named_parameter(number_of_slices_t, number_of_slices, number_of_slices)
CGAL_SW_add_named_parameter(trend_tolerance_t, trend_tolerance, trend_tolerance)
CGAL_SW_add_named_parameter(min_points_per_slice_t, min_points_per_slice, min_points_per_slice)
CGAL_SW_add_named_parameter(reference_direction_t, reference_direction, reference_direction)
CGAL_SW_add_named_parameter(maximum_points_t, maximum_points, maximum_points)
CGAL_SW_add_named_parameter(rugosity_measure_t, rugosity_measure, rugosity_measure)
CGAL_SW_add_named_parameter(vertex_placement_t, vertex_placement, vertex_placement)
CGAL_SW_add_named_parameter(vertex_ids_t, vertex_ids, vertex_ids)
// output meshes
CGAL_SW_add_named_parameter(mesh_kind_t, mesh_kind, mesh_kind)
CGAL_SW_add_named_parameter(use_colors_t, use_colors, use_colors)

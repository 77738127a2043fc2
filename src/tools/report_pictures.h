// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pictures of car_resize's --report: what a person looks at to judge a
// result. Every picture shows its models from one camera, so that the
// panels compare, and says what its colours mean.

#ifndef CAR3_TOOLS_REPORT_PICTURES_H
#define CAR3_TOOLS_REPORT_PICTURES_H

#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>
#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <string>
#include <vector>

#include "render.h"
#include "report.h"

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

using Triangles = std::vector<std::array<std::size_t, 3>>;

// Each picture shows its models with axis `up` (0, 1, 2: x, y, z) pointing up.

/// the model coloured by each per-vertex field (values in [0, 1]), side by side, one legend
Image fields_picture(const std::vector<Vec3>& points, const Triangles& triangles,
                     const std::vector<Field>& fields, int up = 2);

/// the input, its naive scaling by `scale` and the result side by side, plain, framed
/// together so that sizes compare
Image resizing_picture(const std::vector<Vec3>& input, const std::vector<Vec3>& naive,
                       const std::vector<Vec3>& result, const Triangles& triangles,
                       const Vec3& scale, int up = 2);

/// the top of the distortion colour scale: the 98th percentile of the naive
/// scaling's per-face anisotropy, so that the naive panel spans the colours and
/// a few extreme faces do not wash them out; 1 if the naive scaling distorts nothing
double distortion_colour_max(const std::vector<double>& naive_anisotropy);

/// the naive scaling and the result coloured per face by anisotropy (face_anisotropy():
/// 0 for a shape kept, up to `colour_max` and beyond), on one scale, one legend
Image distortion_picture(const std::vector<Vec3>& naive, const std::vector<Vec3>& result,
                         const Triangles& triangles, const std::vector<double>& naive_anisotropy,
                         const std::vector<double>& result_anisotropy, double colour_max,
                         int up = 2);

/// the protective mesh cut in half across the view, at rest and deformed (`deformed`: a
/// position per mesh vertex), its cut faces coloured by the importance of the mesh's
/// vertices: fine and stiff around what matters, coarse and stretched elsewhere
Image protective_mesh_picture(const Protective_mesh& mesh, const std::vector<Vec3>& deformed,
                              const std::vector<double>& importance, int up = 2);

/// a panel per relation (at most `max_panels`), on the input: the vertices it relates
/// orange on one side and blue on the other (of a reflection's plane; of the plane
/// across the motion of a rigid motion's centroid, all orange for a turn about it),
/// the rest grey, under a key. A model without relations gives one plain panel that
/// says so.
Image symmetry_picture(const std::vector<Vec3>& input, const Triangles& triangles,
                       const std::vector<Symmetry_relation>& relations, int up = 2,
                       std::size_t max_panels = 4);

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif

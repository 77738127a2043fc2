// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing models as polygon soups, so that any input (non-manifold,
// open, many components) round-trips with its vertex order and faces intact.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_MODEL_IO_H
#define CGAL_CONTENT_AWARE_RESIZING_3_MODEL_IO_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// true for the extensions read and written: .off .obj .ply .stl (any case)
bool is_supported_model_path(const std::string& path);

/// \ingroup PkgContentAwareResizing3Ref
/// reads an OFF, OBJ, PLY or STL file and validates it: at least one polygon,
/// every index in range, every coordinate finite, some polygon of non-zero
/// area. Throws `Input_error` with a one-line message naming file and problem.
Polygon_soup read_model(const std::string& path);

/// \ingroup PkgContentAwareResizing3Ref
/// the checks `read_model()` makes of what it read, for a soup from
/// elsewhere (a cache); throws `Input_error` naming `name` and the problem
void check_polygon_soup(const Polygon_soup& soup, const std::string& name);

/// \ingroup PkgContentAwareResizing3Ref
/// writes `soup` in the format of the path's extension, atomically: a
/// temporary file beside the target is renamed over it only once complete,
/// so a failure never leaves a partial file. Coordinates read back exactly
/// (OFF in the shortest such form, OBJ and PLY with 17 digits) but in STL,
/// which stores single precision. Throws `Input_error` if the path is
/// unwritable or its extension unknown.
void write_model(const std::string& path, const Polygon_soup& soup);

/// \ingroup PkgContentAwareResizing3Ref
/// the last step of an atomic write: renames `temporary` (written beside
/// `path`) over `path` if `written`, and otherwise, or if the rename fails,
/// removes it and throws `Input_error`
void replace_with_temporary(const std::string& temporary, const std::string& path, bool written);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif

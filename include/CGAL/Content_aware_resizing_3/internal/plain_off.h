// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fast path of read_model() for the plain ASCII OFF most models come as.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_PLAIN_OFF_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_PLAIN_OFF_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <optional>
#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// the soup of an OFF file's `text` as CGAL 5.5's reader reads it, if the
/// text is plain ASCII OFF: the keyword OFF alone on its line, then the
/// counts (each at most INT_MAX, as CGAL reads them into int), one vertex of
/// three coordinates a line, one face of its count (at least 3) and indices
/// a line, blank lines between them and nothing after; no comment, colour,
/// normal, leading '+' or non-finite value, and every index in range.
/// nullopt for any other text, which read_model() leaves to CGAL's reader.
std::optional<Polygon_soup> read_plain_off_text(const std::string& text);

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif

// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A file's bytes in one read, for the readers of the library and its tools.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_WHOLE_FILE_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_WHOLE_FILE_H

#include <optional>
#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// the whole file at `path`, or nothing if it is not a regular file that
/// can be read (a FIFO would block)
std::optional<std::string> read_whole_file(const std::string& path);

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif

// Doxygen groups of the package (read by doc/Doxyfile.in only).

/// \defgroup PkgContentAwareResizing3Ref Content_aware_resizing_3 reference
/// The public API of the package: the resizing entry points (`resize()`,
/// `Resizer`, `Model_resizer`), the stages they run (importance, symmetry,
/// protective mesh, embedding, solver, interpolation) and their results.
/// The method is that of the paper *Content-aware model resizing with
/// symmetry preservation* \cgalCite{content-aware-resizing-symmetry}, with
/// its energy corrected as the user guide explains.

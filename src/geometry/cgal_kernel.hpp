#pragma once
// The one CGAL kernel of deixis. Include only from geometry/*.cpp: CGAL stays
// behind the geometry module, and its headers are slow to compile.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace deixis::geo::cgal {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Seg = Kernel::Segment_2;
}  // namespace deixis::geo::cgal

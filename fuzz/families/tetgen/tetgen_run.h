#pragma once
// A thin wrapper around TetGen's library (Si 2015, tetgen.h): piecewise linear complexes or point
// sets in, tetrahedra out, every tetrahedron positively oriented (exact orient3d), TetGen's
// `throw int` failures turned into clear errors. Compiled only with VISORDER_HAVE_TETGEN.
#include "core/vec.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vo::families {

struct TetgenInput {
    std::vector<Vec3> points;
    // One polygon per facet (ids into points); empty for a point set (Delaunay
    // tetrahedralization of the points, no 'p' switch).
    std::vector<std::vector<int32_t>> facets;
    std::vector<Vec3> holes; // a point strictly inside each hole of the PLC
};

struct TetgenOutput {
    std::vector<Vec3> points; // the input points first, in order, then Steiner points
    std::vector<std::array<int32_t, 4>> tets;
    int64_t zero_volume = 0; // tetrahedra TetGen returned with zero volume (kept as they are)
};

// Runs TetGen with `switches` ("Qz" is always added: quiet, zero-based). Deterministic (TetGen
// seeds its own generator). Throws ResourceError for TetGen's out-of-memory and for outputs
// beyond max_points, UsageError("gen FAMILY: TetGen failed (...)") for its other reported
// failures (tiny features, internal errors), and checks that the input points come back first,
// unchanged. TetGen 1.5 asserts or crashes instead of reporting some bad inputs, so they are
// refused first with UsageError("gen FAMILY: TetGen input: ..."): fewer than 4 points,
// non-finite or duplicate points, a flat bounding box, a point set in one plane, facets with
// bad indices; an output without tetrahedra (an open surface) is refused after. Self-
// intersecting surfaces crash it too: callers must pass disjoint, non-intersecting surfaces.
// TetGen runs in a child process (fork + pipe): an assertion or a crash inside it on an input
// that passed these checks becomes UsageError("gen FAMILY: TetGen crashed with signal ...").
// AddressSanitizer builds run it in-process instead (kIsolateTetgen false): the sanitizer's
// allocator is not fork-safe in a threaded process.
extern const bool kIsolateTetgen;

TetgenOutput run_tetgen(const std::string& family, const TetgenInput& in,
                        const std::string& switches, uint64_t max_points);

// The short form of the assertion message a crashed TetGen child wrote to its standard error
// ("tetgen.cxx:11026: Assertion `searchtet->ver != 4' failed."), folded into the crash's one-line
// error; "" when its first line is no TetGen assertion.
std::string tetgen_assertion_text(const std::string& child_stderr);

} // namespace vo::families

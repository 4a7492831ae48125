#pragma once
// Small instances of the fuzzer's mesh families (carved, disconnected, pixelgaps, cyclic, stiff,
// nonconvex) for the tests, the fingerprint of a mesh's arrays, and a Topology check.
#include "mesh/mesh.h"
#include "mesh/topology.h"

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace vo::test {

struct FamilyCase {
    std::string family;
    std::map<std::string, std::string> params;
    std::string label() const;
};
// For GoogleTest's messages: the label.
void PrintTo(const FamilyCase& c, std::ostream* os);

// Every variant of the new families at a small size (TetGen / OpenMesh ones when built).
std::vector<FamilyCase> small_family_cases();

// FNV-1a over the bytes of the points, scalars and connectivity (as families_test.cpp).
uint64_t mesh_fingerprint(const Mesh& m);

bool same_arrays(const Mesh& a, const Mesh& b);

// Builds and validates the Topology and checks what every family promises: no degenerate,
// reoriented or nonconvex cells, no zero-area triangles, agreement with the face matching of
// mesh_checks.h, a closed boundary. Returns the report.
TopologyReport check_family_topology(const Mesh& m);

} // namespace vo::test

#pragma once
// The registry of mesh families: deterministic generators of test meshes from a seed and size
// parameters, used by tests, benchmarks, `visorder gen FAMILY` and the fuzzer. Each family has
// a name, a one-paragraph description, what its seed changes, and its parameters (params.h), so
// that the command line can print `visorder gen FAMILY --help` and validate values.
//
// Families here depend on lib/ only (no TetGen, no OpenMesh). Every generated mesh has one
// point scalar ("scalar") and passes Mesh::validate(); it is conforming (no face shared by more
// than two cells), its boundary is closed, no two cells overlap and no cell has zero volume
// unless a parameter asks for it.
//
// Contract: generators are constructions, not predicates. Coordinates are doubles computed with
// IEEE-exact steps only (+, -, *, /, sqrt, the portable rng.h and detmath.h), hence
// bit-identical everywhere; they are exact dyadic values for sticks, spheres and unrotated,
// unjittered slabs with a power-of-two scale, rounded otherwise. The properties above are
// checked exactly by the tests (tests/fuzz), not at generation time.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/limits.h"
#include "families/params.h"
#include "mesh/mesh.h"

namespace vo::families {

struct FamilyInfo {
    std::string name;
    std::string summary;      // one line, for the family list
    std::string description;  // one paragraph, for --help
    std::string seed_effect;  // what the seed changes ("nothing" for deterministic families)
    std::vector<ParamSpec> params;
    Mesh (*make)(const ParamValues& values, uint64_t seed, const Limits& limits);
};

// All families, in a fixed order.
const std::vector<FamilyInfo>& registry();
// The family of that name, or nullptr.
const FamilyInfo* find_family(const std::string& name);
std::vector<std::string> family_names();

// The text of `visorder gen FAMILY --help`, and the list of families with their summaries.
std::string family_help(const FamilyInfo& family);
std::string families_overview();

// Generates a mesh of `family` from textual parameter values (defaults for those not given).
// Deterministic: the same arguments give bit-identical arrays on every platform. Throws
// UsageError for an unknown family or parameter and for bad values (also combinations such as
// more gaps than layers), ResourceError when the mesh would exceed `limits`.
Mesh generate(const std::string& family, const std::map<std::string, std::string>& params,
              uint64_t seed, const Limits& limits = default_limits());

}  // namespace vo::families

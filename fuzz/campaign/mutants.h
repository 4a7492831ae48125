#pragma once
// Deliberately broken sorters, to show that a short campaign catches each kind of bug the
// sorter could have. They reimplement SXMPVO from lib/'s public pieces (compute_arrows,
// TriangleScan, PnCollector/PnGraph, RelationGraph, depth_first_order, find_cycles) with one step
// changed; lib/ is not touched. The unchanged reimplementation ("mutant-none") is the control:
// campaigns find no failure in it.
//
//   mutant-none       the reimplementation as it should be: per-pixel lists of exterior-face hits
//                     sorted by exact depth, PN pairs (front, back) across each ray-gap
//   mutant-arrows     MPVO arrows reversed for the interior faces of one orientation (normal
//                     with a positive x component)
//   mutant-pn-offset  PN pairs taken off by one entry: the occluded cell is read from the list
//                     entry before the front face (the far side of the far component)
//   mutant-topleft    the top-left rule replaced by >=: a pixel centre on an edge counts for both
//                     faces (and a vertex for all faces around it)
#include "mesh/topology.h"
#include "raster/face_planes.h"
#include "sort/sorter.h"

#include <memory>
#include <string>
#include <vector>

namespace vo::campaign {

enum class Mutation : uint8_t { none, arrows_flip_x, pn_off_by_one, topleft_inclusive };

class MutantSorter : public Sorter {
  public:
    MutantSorter(const Topology& topo, Mutation m);
    std::string name() const override;
    std::string guarantee() const override;
    // Filtered exact like SXMPVO except for the mutated step (single-threaded, one tile).
    SortResult sort(const Camera& cam, const SortOptions& opt) const override;

  private:
    const Topology& topo_;
    FacePlanes planes_;
    Mutation mutation_;
};

std::vector<std::string> mutant_names();
bool is_mutant(const std::string& name);
// nullptr when `name` is not a mutant.
std::unique_ptr<Sorter> make_mutant(const std::string& name, const Topology& topo);

} // namespace vo::campaign

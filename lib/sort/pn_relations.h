#pragma once
// Pseudo-neighbour relations (paper section 4.1): each PN pair found in a PIX list is stored on
// the occluding cell, duplicates removed. During Phase III every thread keeps the paper's
// per-cell lists with move-to-front on a hit (coherent scanning finds a repeated pair at or
// near the head); afterwards the threads' lists are merged into one CSR graph.
#include "raster/abuffer.h"

#include <cstdint>
#include <vector>

namespace vo {

struct PnEvidence {
    int32_t back_tri, front_tri; // exterior triangle ids
    int32_t i, j;                // pixel
};

// One thread's PN lists (move-to-front).
class PnCollector {
  public:
    explicit PnCollector(std::size_t ncells) : head_(ncells, -1) {}
    void add(const PnFound& p);
    int64_t found_at_head() const { return at_head_; }
    int64_t found_deeper() const { return deeper_; }
    std::size_t size() const { return nodes_.size(); }
    std::size_t memory_bytes() const {
        return head_.capacity() * sizeof(int32_t) + nodes_.capacity() * sizeof(Node);
    }

  private:
    friend class PnGraph;
    struct Node {
        int32_t occluder, occluded, next;
        PnEvidence ev;
    };
    std::vector<int32_t> head_;
    std::vector<Node> nodes_;
    int64_t at_head_ = 0, deeper_ = 0;
};

// The merged relations: for each occluding cell the cells it occludes (its dependencies).
class PnGraph {
  public:
    PnGraph() = default;
    PnGraph(std::size_t ncells, const std::vector<PnCollector>& parts);

    bool empty() const { return occluded_.empty(); }
    std::size_t relations() const { return occluded_.size(); }
    // Cells occluded by c: [begin, end) into occluded()/evidence().
    int64_t begin(std::size_t c) const { return offset_.empty() ? 0 : offset_[c]; }
    int64_t end(std::size_t c) const { return offset_.empty() ? 0 : offset_[c + 1]; }
    int32_t occluded(int64_t k) const { return occluded_[static_cast<std::size_t>(k)]; }
    const PnEvidence& evidence(int64_t k) const { return evidence_[static_cast<std::size_t>(k)]; }
    std::size_t memory_bytes() const;
    void validate(std::size_t ncells) const;

  private:
    std::vector<int64_t> offset_;
    std::vector<int32_t> occluded_;
    std::vector<PnEvidence> evidence_;
};

} // namespace vo

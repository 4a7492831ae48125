#include "sort/pn_relations.h"

#include "core/check.h"

#include <algorithm>

namespace vo {

// Section 4.1: if the relation is already in the occluder's list it is moved to the head,
// otherwise added at the head.
void PnCollector::add(const PnFound& p) {
    auto c = static_cast<std::size_t>(p.occluder);
    int32_t prev = -1;
    for (int32_t k = head_[c]; k >= 0; prev = k, k = nodes_[static_cast<std::size_t>(k)].next) {
        if (nodes_[static_cast<std::size_t>(k)].occluded != p.occluded) continue;
        if (prev < 0) {
            ++at_head_;
        } else {
            ++deeper_;
            nodes_[static_cast<std::size_t>(prev)].next = nodes_[static_cast<std::size_t>(k)].next;
            nodes_[static_cast<std::size_t>(k)].next = head_[c];
            head_[c] = k;
        }
        return;
    }
    nodes_.push_back({p.occluder, p.occluded, head_[c], {p.back_id, p.front_id, p.i, p.j}});
    head_[c] = static_cast<int32_t>(nodes_.size() - 1);
}

// Counting sort of every thread's nodes by occluder (thread order kept, so the first thread's
// evidence wins for a pair found by two), then duplicates across threads removed per cell.
PnGraph::PnGraph(std::size_t ncells, const std::vector<PnCollector>& parts) {
    std::size_t total = 0;
    for (const auto& p : parts) total += p.nodes_.size();
    if (total == 0) return;
    std::vector<int64_t> count(ncells + 1, 0);
    for (const auto& p : parts)
        for (const auto& n : p.nodes_) ++count[static_cast<std::size_t>(n.occluder) + 1];
    for (std::size_t c = 0; c < ncells; ++c) count[c + 1] += count[c];
    std::vector<int32_t> occ(total);
    std::vector<PnEvidence> ev(total);
    std::vector<int64_t> fill(count.begin(), count.end() - 1);
    for (const auto& p : parts)
        for (const auto& n : p.nodes_) {
            auto k = static_cast<std::size_t>(fill[static_cast<std::size_t>(n.occluder)]++);
            occ[k] = n.occluded, ev[k] = n.ev;
        }
    offset_.assign(ncells + 1, 0);
    occluded_.reserve(total), evidence_.reserve(total);
    std::vector<std::size_t> idx;
    for (std::size_t c = 0; c < ncells; ++c) {
        auto b = static_cast<std::size_t>(count[c]), e = static_cast<std::size_t>(count[c + 1]);
        if (e - b <= 1) { // nothing to merge
            if (e > b) occluded_.push_back(occ[b]), evidence_.push_back(ev[b]);
            offset_[c + 1] = static_cast<int64_t>(occluded_.size());
            continue;
        }
        idx.resize(e - b);
        for (std::size_t k = b; k < e; ++k) idx[k - b] = k;
        std::stable_sort(idx.begin(), idx.end(),
                         [&](std::size_t x, std::size_t y) { return occ[x] < occ[y]; });
        for (std::size_t k = 0; k < idx.size(); ++k) {
            if (k > 0 && occ[idx[k]] == occ[idx[k - 1]]) continue;
            occluded_.push_back(occ[idx[k]]);
            evidence_.push_back(ev[idx[k]]);
        }
        offset_[c + 1] = static_cast<int64_t>(occluded_.size());
    }
}

std::size_t PnGraph::memory_bytes() const {
    return offset_.capacity() * sizeof(int64_t) + occluded_.capacity() * sizeof(int32_t) +
           evidence_.capacity() * sizeof(PnEvidence);
}

void PnGraph::validate(std::size_t ncells) const {
    if (offset_.empty()) {
        VO_CHECK(occluded_.empty());
        return;
    }
    VO_CHECK(offset_.size() == ncells + 1 &&
             offset_.back() == static_cast<int64_t>(occluded_.size()));
    for (std::size_t c = 0; c < ncells; ++c) {
        VO_CHECK(offset_[c] <= offset_[c + 1]);
        for (int64_t k = offset_[c]; k < offset_[c + 1]; ++k) {
            VO_CHECK(occluded_[static_cast<std::size_t>(k)] >= 0 &&
                     static_cast<std::size_t>(occluded_[static_cast<std::size_t>(k)]) < ncells);
            if (k > offset_[c])
                VO_CHECK(occluded_[static_cast<std::size_t>(k)] >
                         occluded_[static_cast<std::size_t>(k - 1)]);
        }
    }
}

} // namespace vo

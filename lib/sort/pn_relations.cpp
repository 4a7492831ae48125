#include "sort/pn_relations.h"

#include <algorithm>

#include "core/check.h"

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

PnGraph::PnGraph(std::size_t ncells, const std::vector<PnCollector>& parts) {
    std::size_t total = 0;
    for (const auto& p : parts) total += p.nodes_.size();
    if (total == 0) return;
    struct Item {
        int32_t occluder, occluded;
        PnEvidence ev;
    };
    std::vector<Item> items;
    items.reserve(total);
    for (const auto& p : parts)
        for (const auto& n : p.nodes_) items.push_back({n.occluder, n.occluded, n.ev});
    // Stable: the first thread's (first found) evidence is kept for duplicates across threads.
    std::stable_sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
        return x.occluder < y.occluder || (x.occluder == y.occluder && x.occluded < y.occluded);
    });
    offset_.assign(ncells + 1, 0);
    for (std::size_t k = 0; k < items.size(); ++k) {
        if (k > 0 && items[k].occluder == items[k - 1].occluder && items[k].occluded == items[k - 1].occluded)
            continue;
        ++offset_[static_cast<std::size_t>(items[k].occluder) + 1];
        occluded_.push_back(items[k].occluded);
        evidence_.push_back(items[k].ev);
    }
    for (std::size_t c = 0; c < ncells; ++c) offset_[c + 1] += offset_[c];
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
    VO_CHECK(offset_.size() == ncells + 1 && offset_.back() == static_cast<int64_t>(occluded_.size()));
    for (std::size_t c = 0; c < ncells; ++c) {
        VO_CHECK(offset_[c] <= offset_[c + 1]);
        for (int64_t k = offset_[c]; k < offset_[c + 1]; ++k) {
            VO_CHECK(occluded_[static_cast<std::size_t>(k)] >= 0 &&
                     static_cast<std::size_t>(occluded_[static_cast<std::size_t>(k)]) < ncells);
            if (k > offset_[c]) VO_CHECK(occluded_[static_cast<std::size_t>(k)] > occluded_[static_cast<std::size_t>(k - 1)]);
        }
    }
}

}  // namespace vo

#include "sort/sorter.h"

#include "core/check.h"
#include "core/error.h"
#include "sort/baselines.h"
#include "sort/sxmpvo.h"

namespace vo {

std::unique_ptr<Sorter> make_sorter(const std::string& name, const Topology& topo,
                                    unsigned threads) {
    if (name == "sxmpvo") return std::make_unique<SxmpvoSorter>(topo, true, threads);
    if (name == "mpvo") return std::make_unique<SxmpvoSorter>(topo, false, threads);
    if (name == "mpvonc") return std::make_unique<MpvoncSorter>(topo, threads);
    using Metric = CentroidSorter::Metric;
    if (name == "centroid") return std::make_unique<CentroidSorter>(topo, Metric::distance);
    if (name == "centroid-vtk") return std::make_unique<CentroidSorter>(topo, Metric::view_depth);
    if (name == "power") return std::make_unique<PowerSorter>(topo);
    std::string known;
    for (const auto& n : sorter_names()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown sorter '" + name + "' (known: " + known + ")");
}

std::vector<std::string> sorter_names() {
    return {"sxmpvo", "mpvo", "mpvonc", "centroid", "centroid-vtk", "power"};
}

void validate_order(const std::vector<int32_t>& order, std::size_t n) {
    VO_CHECK(order.size() == n);
    std::vector<uint8_t> seen(n, 0);
    for (int32_t c : order) {
        VO_CHECK(c >= 0 && static_cast<std::size_t>(c) < n);
        VO_CHECK(!seen[static_cast<std::size_t>(c)]);
        seen[static_cast<std::size_t>(c)] = 1;
    }
}

} // namespace vo

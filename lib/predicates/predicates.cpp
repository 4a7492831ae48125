#include "predicates/predicates.h"

#include <algorithm>

namespace vo {

const char* to_string(PredicateKind k) {
    switch (k) {
    case PredicateKind::orient2d:
        return "orient2d";
    case PredicateKind::orient3d:
        return "orient3d";
    case PredicateKind::orient_dir:
        return "orient_dir";
    case PredicateKind::ray_side:
        return "ray_side";
    case PredicateKind::det_dir:
        return "det_dir";
    case PredicateKind::cross_dot:
        return "cross_dot";
    case PredicateKind::volume:
        return "volume";
    case PredicateKind::pixel_edge:
        return "pixel_edge";
    case PredicateKind::hit_depth:
        return "hit_depth";
    case PredicateKind::arrow:
        return "arrow";
    case PredicateKind::orient_edges:
        return "orient_edges";
    case PredicateKind::count:
        break;
    }
    return "?";
}

PredicateKind parse_predicate_kind(const std::string& s) {
    for (int k = 0; k < kPredicateKinds; ++k)
        if (s == to_string(static_cast<PredicateKind>(k))) return static_cast<PredicateKind>(k);
    return PredicateKind::count;
}

namespace {
std::uint64_t sum(const std::array<std::uint64_t, kPredicateKinds>& a) {
    std::uint64_t t = 0;
    for (auto v : a) t += v;
    return t;
}
} // namespace

std::uint64_t ExactStats::total() const {
    return sum(uncertain);
}

std::uint64_t ExactStats::audited_total() const {
    return sum(audited);
}

std::uint64_t ExactStats::disagreements() const {
    return sum(disagreed);
}

void ExactStats::record_disagreement(const AuditFinding& f) {
    ++disagreed[static_cast<std::size_t>(f.kind)];
    if (first_disagreement.empty()) first_disagreement = f;
}

ExactStats& ExactStats::operator+=(const ExactStats& o) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(kPredicateKinds); ++i) {
        uncertain[i] += o.uncertain[i];
        audited[i] += o.audited[i];
        disagreed[i] += o.disagreed[i];
        bound_use[i] = std::max(bound_use[i], o.bound_use[i]);
    }
    if (first_disagreement.empty()) first_disagreement = o.first_disagreement;
    return *this;
}

// Each term det(p[t0] - p0, p[t1] - p0, p[t2] - p0) is an orient3d-shaped evaluation with 8
// roundings per monomial; summing ntris terms left to right adds at most ntris - 1 roundings.
Sign closed_volume(const Vec3* p, const int (*tris)[3], int ntris, ExactContext& ctx) {
    double sum = 0, mag = 0, f = 0;
    for (int t = 0; t < ntris; ++t) {
        Vec3 a = p[tris[t][0]] - p[0], b = p[tris[t][1]] - p[0], c = p[tris[t][2]] - p[0];
        double m;
        sum += detail::det3(a, b, c, m);
        mag += m;
        f = std::fmax(
            f, std::fmax(detail::max_abs3(a), std::fmax(detail::max_abs3(b), detail::max_abs3(c))));
    }
    return decide(
        ctx, PredicateKind::volume, sum, detail::poly_bound(mag, f, 8 + ntris, 3),
        [&] { return exact::closed_volume(p, tris, static_cast<std::size_t>(ntris)); },
        [&] {
            AuditInputs in{"closed_volume(p, tris): the cell's points", {}};
            for (int t = 0; t < ntris; ++t)
                for (int k = 0; k < 3; ++k) in.n = std::max(in.n, std::min(8, tris[t][k] + 1));
            for (int k = 0; k < in.n; ++k) in.p[static_cast<std::size_t>(k)] = p[k];
            return in;
        });
}

} // namespace vo
